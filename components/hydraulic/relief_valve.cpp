#include "components/hydraulic/relief_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

namespace {

using RV = ReliefValve;

// At most one of p_range, p_full, gradient (the core checks the alternatives).
double ReliefRange(const core::Parameters& p) {
  double r = 0.0;
  if (p.Given(RV::kPRange)) {
    r = p.Get(RV::kPRange);
  } else if (p.Given(RV::kPFull)) {
    if (!p.Given(RV::kPCrack)) p.Fail(RV::kPFull, "needs p_crack (with the input p_set give p_range)");
    r = p.Get(RV::kPFull) - p.Get(RV::kPCrack);
  } else if (p.Given(RV::kGradient)) {
    if (!p.Given(RV::kQNom)) p.Fail(RV::kGradient, "needs q_nom, the flow at the full-open pressure");
    r = p.Get(RV::kQNom) / p.Get(RV::kGradient);
  } else {
    if (!p.Given(RV::kPCrack)) {
      p.Fail(RV::kPRange, "give p_range when the cracking pressure comes from the input p_set");
    }
    r = 0.05 * p.Get(RV::kPCrack);
  }
  if (!(r > 0.0)) p.Fail(p.Given(RV::kPFull) ? RV::kPFull : RV::kPRange, "the regulation range must be positive");
  return r;
}

PressureOpenedOrifice ReliefLaw(const core::Parameters& p) {
  PressureOpenedOrifice v;
  v.law = ReadFlowLaw(p);
  v.p_range = ReliefRange(p);
  v.f = p.Get(RV::kF);
  v.gauge = p.Get(RV::kControl) == "gauge";
  const double p_full = p.Get(RV::kPCrack) + v.p_range;  // NaN without p_crack
  v.a_max = ReadMaxArea(p, v.law, RV::kQNom, p_full);
  v.a_leak = ReadLeakArea(p, RV::kALeak, v.a_max);
  return v;
}

}  // namespace

ReliefValve::ReliefValve(const core::Parameters& p)
    : Component(p), p_crack_(p.Get(kPCrack)), valve_(ReliefLaw(p)) {}

void ReliefValve::CheckConnections() const {
  if (std::isnan(p_crack_) && !Connected(kSet)) FailParameter(kPCrack, "give p_crack, or connect the input 'p_set'");
}

}  // namespace hydromech::hydraulic
