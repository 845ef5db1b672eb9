#include "components/hydraulic/valve_laws.hpp"

#include <numbers>

namespace hydromech::hydraulic {

double AreaForFlow(double q, double dp, double rho, double mu, double Cd, double delta) {
  // OrificeFlow is increasing in the area; bracket, then bisect in log space.
  double lo = 1e-16, hi = 1.0;
  while (OrificeFlow(dp, hi, rho, mu, Cd, delta) < q && hi < 1e6) hi *= 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    if (OrificeFlow(dp, mid, rho, mu, Cd, delta) < q) {
      lo = mid;
    } else {
      hi = mid;
    }
    if (hi - lo < 1e-14 * hi) break;
  }
  return 0.5 * (lo + hi);
}

FlowLaw ReadFlowLaw(const core::Parameters& p) {
  return FlowLaw{p.fluid().rho, p.fluid().Mu(), p.Get(valve::kCd), p.Get(valve::kDelta)};
}

double ReadMaxArea(const core::Parameters& p, const FlowLaw& law, const core::RealParam& q_nom, double dp_nom) {
  if (p.Given(valve::kMaxArea)) return p.Get(valve::kMaxArea);
  if (p.Given(valve::kDiameter)) return std::numbers::pi / 4.0 * p.Get(valve::kDiameter) * p.Get(valve::kDiameter);
  if (!(dp_nom > 0.0)) p.Fail(q_nom, "needs a positive full-open pressure drop to size the area");
  return law.AreaFor(p.Get(q_nom), dp_nom);
}

double ReadLeakArea(const core::Parameters& p, const core::RealParam& a_leak, double a_max, double rel) {
  if (!p.Given(a_leak)) return rel * a_max;
  if (!(p.Get(a_leak) < a_max)) p.Fail(a_leak, "must be below the full-open area");
  return p.Get(a_leak);
}

}  // namespace hydromech::hydraulic
