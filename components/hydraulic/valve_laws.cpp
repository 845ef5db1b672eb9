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
  return FlowLaw{p.fluid().rho, p.fluid().Mu(), p.Real("Cd"), p.Real("delta")};
}

core::ParamDecl CdParam() { return {"Cd", "1", "discharge coefficient (turbulent limit of 3.99)", 0.611, 0.0, 1.0}; }
core::ParamDecl DeltaParam() { return {"delta", "1", "laminar flow coefficient of 3.99", 0.137, 0.0, 10.0}; }
core::ParamDecl SmoothingParam(double default_f) {
  return {"f", "1", "smoothing factor of the opening (spec 3.2a); 0: the exact clamp, its ends events", default_f,
          0.0, 1.0};
}
core::ParamDecl OptionalParam(const char* name, const char* unit, const char* doc) {
  return core::OptionalReal(name, unit, doc);
}

double ReadMaxArea(const core::Parameters& p, const FlowLaw& law, double dp_nom) {
  const int given = int(p.Given("A_max")) + int(p.Given("d")) + int(p.Given("q_nom"));
  if (given != 1) p.Fail("A_max", "give exactly one of A_max, d or q_nom");
  if (p.Given("A_max")) {
    if (p.Real("A_max") <= 0.0) p.Fail("A_max", "must be positive");
    return p.Real("A_max");
  }
  if (p.Given("d")) {
    if (p.Real("d") <= 0.0) p.Fail("d", "must be positive");
    return std::numbers::pi / 4.0 * p.Real("d") * p.Real("d");
  }
  if (p.Real("q_nom") <= 0.0) p.Fail("q_nom", "must be positive");
  if (!(dp_nom > 0.0)) p.Fail("q_nom", "needs a positive full-open pressure drop to size the area");
  return law.AreaFor(p.Real("q_nom"), dp_nom);
}

double ReadLeakArea(const core::Parameters& p, double a_max, double rel) {
  const double a = p.Given("A_leak") ? p.Real("A_leak") : rel * a_max;
  if (!(a > 0.0 && a < a_max)) p.Fail("A_leak", "must lie strictly between 0 and the full-open area");
  return a;
}

}  // namespace hydromech::hydraulic
