#include "components/hydraulic/volume.hpp"

namespace hydromech::hydraulic {

Volume::Volume(const core::Parameters& p) : Component(p), V_(p.Get(kV)), p0_(p.Get(kP0)), fluid_(p.shared_fluid()) {}

}  // namespace hydromech::hydraulic
