#include "components/hydraulic/tank.hpp"

namespace hydromech::hydraulic {

Tank::Tank(const core::Parameters& p) : Component(p), p_(p.Get(kP)) {}

}  // namespace hydromech::hydraulic
