#include "components/hydraulic/relief_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

namespace {

double ReliefRange(const core::Parameters& p) {
  const int given = int(p.Given("p_range")) + int(p.Given("p_full")) + int(p.Given("gradient"));
  if (given > 1) p.Fail("p_range", "give at most one of p_range, p_full or gradient");
  double r = 0.0;
  if (p.Given("p_range")) {
    r = p.Real("p_range");
  } else if (p.Given("p_full")) {
    if (!p.Given("p_crack")) p.Fail("p_full", "needs p_crack (with the input p_set give p_range)");
    r = p.Real("p_full") - p.Real("p_crack");
  } else if (p.Given("gradient")) {
    if (!p.Given("q_nom")) p.Fail("gradient", "needs q_nom, the flow at the full-open pressure");
    if (p.Real("gradient") <= 0.0) p.Fail("gradient", "must be positive");
    r = p.Real("q_nom") / p.Real("gradient");
  } else {
    if (!p.Given("p_crack")) p.Fail("p_range", "give p_range when the cracking pressure comes from the input p_set");
    r = 0.05 * p.Real("p_crack");
  }
  if (!(r > 0.0)) p.Fail(p.Given("p_full") ? "p_full" : "p_range", "the regulation range must be positive");
  return r;
}

PressureOpenedOrifice ReliefLaw(const core::Parameters& p) {
  PressureOpenedOrifice v;
  v.law = ReadFlowLaw(p);
  v.p_range = ReliefRange(p);
  v.f = p.Real("f");
  const std::string& control = p.Text("control");
  if (control != "differential" && control != "gauge") p.Fail("control", "expected differential or gauge");
  v.gauge = control == "gauge";
  const double p_full = p.Given("p_crack") ? p.Real("p_crack") + v.p_range : std::nan("");
  v.a_max = ReadMaxArea(p, v.law, p_full);
  v.a_leak = ReadLeakArea(p, v.a_max);
  return v;
}

}  // namespace

ReliefValve::ReliefValve(const core::Parameters& p)
    : Component(p),
      p_crack_(p.Given("p_crack") ? p.Real("p_crack") : std::nan("")),
      valve_(ReliefLaw(p)),
      name_(p.instance()) {}

void ReliefValve::Start(double*, double*) const {
  if (std::isnan(p_crack_) && !Connected(kSet)) {
    throw core::InputError(name_ + ": hydraulic.ReliefValve needs p_crack or a connected input p_set");
  }
}

}  // namespace hydromech::hydraulic
