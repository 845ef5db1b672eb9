#include "components/hydraulic/pump.hpp"

namespace hydromech::hydraulic {

Pump::Pump(const core::Parameters& p)
    : Component(p),
      q_max_(p.Real("q_max")),
      p_set_(p.Real("p_set")),
      p_band_(p.Real("p_band")),
      g_leak_(p.Given("G_leak") ? p.Real("G_leak") : (1.0 - p.Real("eta_v")) * p.Real("q_max") / p.Real("p_set")),
      tau_(p.Real("tau")),
      eps0_(p.Real("eps0")),
      f_(p.Real("f")) {
  if (!(q_max_ > 0.0)) p.Fail("q_max", "must be positive");
  if (!(p_set_ > 0.0)) p.Fail("p_set", "must be positive");
  if (!(p_band_ > 0.0 && p_band_ <= p_set_)) p.Fail("p_band", "must lie in (0, p_set]");
  if (g_leak_ < 0.0) p.Fail("G_leak", "must not be negative");
}

void Pump::Start(double* y, double*) const {
  if (tau_ > 0.0) y[3] = eps0_;
}

}  // namespace hydromech::hydraulic
