#include "components/hydraulic/servo_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

namespace {

/// Exactly one of the alternatives `a` (a single parameter) and `b` (several) is given.
bool UseFirst(const core::Parameters& p, const std::string& a, std::initializer_list<const char*> b) {
  bool any_b = false;
  std::string names;
  for (const char* n : b) {
    any_b |= p.Given(n);
    names += std::string(names.empty() ? "" : ", ") + n;
  }
  if (p.Given(a) == any_b) p.Fail(a, "give " + a + " or " + names + (p.Given(a) ? ", not both" : ""));
  if (!any_b) return true;
  for (const char* n : b) {
    if (!p.Given(n)) p.Fail(n, "needed together with " + names);
  }
  return false;
}

double Positive(const core::Parameters& p, const char* name) {
  const double v = p.Real(name);
  if (!(v > 0.0)) p.Fail(name, "must be positive");
  return v;
}

/// Turbulent orifice coefficient Cd sqrt(2/rho) [m^3/s per m^2 sqrt(Pa)] (3.89).
double TurbulentCoefficient(const core::Parameters& p) { return Positive(p, "Cd") * std::sqrt(2.0 / p.fluid().rho); }

double AreaGradient(const core::Parameters& p) {
  if (UseFirst(p, "w", {"Q_rated", "I_rated", "I_lin"})) return Positive(p, "w");
  // (4.4)-(4.7): two orifices in series at dp_rated/2 each pass Q_rated at I_lin; the
  // linear characteristic reaches Q_rated I_rated/I_lin (4.3) at x = 1 (I = I_rated).
  const double q_lin = Positive(p, "Q_rated") * Positive(p, "I_rated") / Positive(p, "I_lin");
  return std::sqrt(2.0) * q_lin / (TurbulentCoefficient(p) * std::sqrt(Positive(p, "dp_rated")));
}

double MinimumOpening(const core::Parameters& p, double w) {
  if (UseFirst(p, "x0", {"QS0", "dp_QS0"})) return Positive(p, "x0");
  // (4.8): QS0 = 2 K sqrt(dp) x0 / sqrt(1 + f(0)) = sqrt(2) K sqrt(dp) x0, K = Cd sqrt(2/rho) w.
  return Positive(p, "QS0") / (std::sqrt(2.0) * TurbulentCoefficient(p) * w * std::sqrt(Positive(p, "dp_QS0")));
}

double Leakage(const core::Parameters& p) {
  if (UseFirst(p, "k", {"PA_x0"})) return p.Real("k");
  const double r = p.Real("PA_x0");
  if (!(r > 0.8 && r < 1.0)) {
    p.Fail("PA_x0", "must lie in (0.8, 1): k = sqrt(r/(1-r))/2 - 1 is positive only for r > 0.8 (4.12)");
  }
  return ServoLeakageCoefficient(r);
}

}  // namespace

double ServoLeakageCoefficient(double r) { return 0.5 * std::sqrt(r / (1.0 - r)) - 1.0; }

ServoValve::ServoValve(const core::Parameters& p)
    : Component(p),
      Cd_(p.Real("Cd")),
      delta_(Positive(p, "delta")),
      rho_(p.fluid().rho),
      mu_(p.fluid().Mu()),
      w_(AreaGradient(p)),
      x0_(MinimumOpening(p, w_)),
      k_(Leakage(p)),
      w0_(Positive(p, "w0")),
      zeta_(p.Real("zeta")),
      u0_(p.Real("u0")),
      x_smooth_(p.Real("x_smooth")),
      V_blocked_(p.Real("V_blocked")),
      fluid_(p.fluid()) {
  // Both branches must stay positive over the blend: x_smooth < x0/2 and k x_smooth < x0/2.
  if (!(x_smooth_ < 0.5 * x0_ && k_ * x_smooth_ < 0.5 * x0_)) {
    p.Fail("x_smooth", "must be below x0/2 and x0/(2k)");
  }
}

bool ServoValve::MayDepend(int r, int c) const {
  const int spool = num_ports() + kSpool, velocity = num_ports() + kSpoolVelocity;
  if (r <= kB) return c <= kB || c == spool;             // bridge flows: pressures, spool position
  if (r == kX) return c == kX || c == spool;             // output x = x_spool
  if (r == spool) return c == spool || c == velocity;    // x' = v
  if (r == velocity) return c == spool || c == velocity || c == kU;
  return false;                                          // the input slot carries no equation
}

}  // namespace hydromech::hydraulic
