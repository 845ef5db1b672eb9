#include "components/mechanical/inertia.hpp"

namespace hydromech::mechanical {

Inertia::Inertia(const core::Parameters& p) : Component(p), J_(p.Real("J")), phi0_(p.Real("phi0")), w0_(p.Real("w0")) {
  if (!(J_ > 0.0)) p.Fail("J", "must be positive");
}

void Inertia::Start(double* y, double* yp) const {
  y[0] = phi0_;
  y[1] = w0_;
  yp[0] = w0_;
}

}  // namespace hydromech::mechanical
