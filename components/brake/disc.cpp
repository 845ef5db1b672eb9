#include "components/brake/disc.hpp"

#include <algorithm>

namespace hydromech::brake {

Disc::Disc(const core::Parameters& p)
    : Component(p), w_eps_(p.Get(kWEps)), stick_slip_(p.Get(kModel) == "stick-slip") {
  const double DB = p.Get(kDB), wl = p.Get(kWl), mu = p.Get(kMu);
  if (!(DB > wl)) p.Fail(kDB, "the disc diameter must exceed the lining width wl");
  const double mu_s = p.GetOr(kMuS, mu);
  if (mu_s < mu) p.Fail(kMuS, "the static friction coefficient must not be below mu");
  static_ratio_ = mu > 0.0 ? mu_s / mu : 1.0;
  lever_ = 2.0 * mu * (DB - wl) / 2.0;
  law_ = mechanical::StickSlip{.k = p.Get(kKStick), .d = p.Get(kDStick), .state = kState, .anchor = kAnchor};
}

void Disc::InitialModes(const core::Locals<double>& x, const double*, double* modes) const {
  law_.Initial(x.phi(kFlange), x.phi_dot(kFlange), w_eps_, modes);
}

void Disc::OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const {
  law_.Event(x.phi(kFlange), x.phi_dot(kFlange), lever_ * std::max(x.in(kFC), 0.0), crossed, modes);
}

}  // namespace hydromech::brake
