#include "components/hydraulic/piston.hpp"

namespace hydromech::hydraulic {

double Piston::SignedArea(const core::Parameters& p) {
  const double direction = p.Real("direction");
  if (direction != -1.0 && direction != 1.0) p.Fail("direction", "must be -1 or +1");
  return direction * p.Real("A");
}

Piston::Piston(const core::Parameters& p) : Component(p), signed_area_(SignedArea(p)) {}

}  // namespace hydromech::hydraulic
