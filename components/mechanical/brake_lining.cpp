#include "components/mechanical/brake_lining.hpp"

#include "components/mechanical/preload.hpp"

namespace hydromech::mechanical {

BrakeLining::BrakeLining(const core::Parameters& p)
    : Component(p),
      E0_(p.Real("E0")),
      Emax_(p.Real("Emax")),
      tau_(p.Real("tau")),
      tl_(p.Real("tl")),
      area_(p.Real("wl") * p.Real("hl")) {
  if (!(Emax_ > 0.0)) p.Fail("Emax", "must be positive");
  if (!(tau_ > 0.0)) p.Fail("tau", "must be positive");
  if (!(tl_ > 0.0)) p.Fail("tl", "must be positive");
  if (!(area_ > 0.0)) p.Fail("wl", "wl and hl must be positive");
  // sigma grows without bound (slope -> Emax > 0): bracket F_pre by doubling the strain.
  const auto force = [this](const auto& eps) { return area_ * Stress(eps); };
  double eps_hi = 1.0;
  if (p.Given("F_pre")) {
    while (force(eps_hi) < p.Real("F_pre") && eps_hi < 1e12) eps_hi *= 2.0;
  }
  eps_pre_ = PreloadDeflection(p, "eps_pre", "F_pre", force, 0.0, eps_hi, "strain " + std::to_string(eps_hi));
}

}  // namespace hydromech::mechanical
