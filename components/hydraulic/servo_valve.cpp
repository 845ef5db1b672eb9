#include "components/hydraulic/servo_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

namespace {

/// Turbulent orifice coefficient Cd sqrt(2/rho) [m^3/s per m^2 sqrt(Pa)] (3.89).
double TurbulentCoefficient(const core::Parameters& p) {
  return p.Get(ServoValve::kCd) * std::sqrt(2.0 / p.fluid().rho);
}

double AreaGradient(const core::Parameters& p) {
  if (p.Given(ServoValve::kW)) return p.Get(ServoValve::kW);
  // (4.4)-(4.7): two orifices in series at dp_rated/2 each pass Q_rated at I_lin; the
  // linear characteristic reaches Q_rated I_rated/I_lin (4.3) at x = 1 (I = I_rated).
  const double q_lin = p.Get(ServoValve::kQRated) * p.Get(ServoValve::kIRated) / p.Get(ServoValve::kILin);
  return std::sqrt(2.0) * q_lin / (TurbulentCoefficient(p) * std::sqrt(p.Get(ServoValve::kDpRated)));
}

double MinimumOpening(const core::Parameters& p, double w) {
  if (p.Given(ServoValve::kX0)) return p.Get(ServoValve::kX0);
  // (4.8): QS0 = 2 K sqrt(dp) x0 / sqrt(1 + f(0)) = sqrt(2) K sqrt(dp) x0, K = Cd sqrt(2/rho) w.
  return p.Get(ServoValve::kQS0) /
         (std::sqrt(2.0) * TurbulentCoefficient(p) * w * std::sqrt(p.Get(ServoValve::kDpQS0)));
}

double Leakage(const core::Parameters& p) {
  return p.Given(ServoValve::kK) ? p.Get(ServoValve::kK) : ServoLeakageCoefficient(p.Get(ServoValve::kPAx0));
}

}  // namespace

double ServoLeakageCoefficient(double r) { return 0.5 * std::sqrt(r / (1.0 - r)) - 1.0; }

ServoValve::ServoValve(const core::Parameters& p)
    : Component(p),
      Cd_(p.Get(kCd)),
      delta_(p.Get(kDelta)),
      rho_(p.fluid().rho),
      mu_(p.fluid().Mu()),
      w_(AreaGradient(p)),
      x0_(MinimumOpening(p, w_)),
      k_(Leakage(p)),
      w0_(p.Get(kW0)),
      zeta_(p.Get(kZeta)),
      u0_(p.Get(kU0)),
      x_smooth_(p.Get(kXSmooth)),
      V_blocked_(p.Get(kVBlocked)),
      fluid_(p.shared_fluid()) {
  // Both branches must stay positive over the blend: x_smooth < x0/2 and k x_smooth < x0/2.
  if (!(x_smooth_ < 0.5 * x0_ && k_ * x_smooth_ < 0.5 * x0_)) {
    p.Fail(kXSmooth, "must be below x0/2 and x0/(2k)");
  }
}

void ServoValve::DeclarePattern(core::Pattern& p) const {
  for (core::HydraulicPort port : {kP, kT, kA, kB}) p.Only(port, {kP, kT, kA, kB, kSpool});  // bridge flows
  p.Only(kX, {kX, kSpool});                       // output x = x_spool
  p.Only(kSpool, {kSpool, kSpoolVelocity});       // x' = v
  p.Only(kSpoolVelocity, {kSpool, kSpoolVelocity, kU});
  p.None(kU);                                     // the input slot carries no equation
}

}  // namespace hydromech::hydraulic
