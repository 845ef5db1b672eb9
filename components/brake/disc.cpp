#include "components/brake/disc.hpp"

#include <algorithm>

namespace hydromech::brake {

Disc::Disc(const core::Parameters& p)
    : Component(p), w_eps_(p.Real("w_eps")), stick_slip_(p.Text("model") == "stick-slip") {
  const double DB = p.Real("DB"), wl = p.Real("wl"), mu = p.Real("mu");
  if (!(DB > wl)) p.Fail("DB", "the disc diameter must exceed the lining width wl");
  if (!(w_eps_ > 0.0)) p.Fail("w_eps", "must be positive");
  if (!stick_slip_ && p.Text("model") != "tanh") p.Fail("model", "must be \"stick-slip\" or \"tanh\"");
  const double mu_s = p.Given("mu_s") ? p.Real("mu_s") : mu;
  if (mu_s < mu) p.Fail("mu_s", "the static friction coefficient must not be below mu");
  static_ratio_ = mu > 0.0 ? mu_s / mu : 1.0;
  lever_ = 2.0 * mu * (DB - wl) / 2.0;
  law_ = mechanical::StickSlip{p.Real("k_stick"), p.Real("d_stick"), kState};
  if (!(law_.k > 0.0)) p.Fail("k_stick", "must be positive");
}

void Disc::InitialModes(const core::Locals<double>& x, const double*, double* modes) const {
  law_.Initial(x.across(kFlange), x.across_dot(kFlange), w_eps_, modes);
}

void Disc::OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const {
  law_.Event(x.across(kFlange), x.across_dot(kFlange), lever_ * std::max(x.in(kFC), 0.0), crossed, modes);
}

}  // namespace hydromech::brake
