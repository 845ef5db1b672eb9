#include "components/mechanical/mass.hpp"

namespace hydromech::mechanical {

Mass::Mass(const core::Parameters& p) : Component(p), m_(p.Real("m")), s0_(p.Real("s0")), v0_(p.Real("v0")) {
  if (m_ <= 0.0) p.Fail("m", "must be positive");
}

void Mass::Start(double* y, double* yp) const {
  y[0] = s0_;
  y[1] = v0_;
  yp[0] = v0_;
}

}  // namespace hydromech::mechanical
