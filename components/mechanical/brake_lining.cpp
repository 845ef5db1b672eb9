#include "components/mechanical/brake_lining.hpp"

#include "components/mechanical/preload.hpp"

namespace hydromech::mechanical {

BrakeLining::BrakeLining(const core::Parameters& p)
    : Component(p),
      E0_(p.Get(kE0)),
      Emax_(p.Get(kEmax)),
      tau_(p.Get(kTau)),
      tl_(p.Get(kTl)),
      area_(p.Get(kWl) * p.Get(kHl)) {
  // sigma grows without bound (slope -> Emax > 0): bracket F_pre by doubling the strain.
  const auto force = [this](const auto& eps) { return area_ * Stress(eps); };
  double eps_hi = 1.0;
  if (p.Given(kFPre)) {
    while (force(eps_hi) < p.Get(kFPre) && eps_hi < 1e12) eps_hi *= 2.0;
  }
  eps_pre_ = PreloadDeflection(p, kEpsPre, kFPre, force, 0.0, eps_hi, "strain " + std::to_string(eps_hi));
}

}  // namespace hydromech::mechanical
