#include "components/hydraulic/piston.hpp"

namespace hydromech::hydraulic {

Piston::Piston(const core::Parameters& p) : Component(p), signed_area_(piston::SignedArea(p)) {}

}  // namespace hydromech::hydraulic
