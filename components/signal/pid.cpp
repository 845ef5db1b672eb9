#include "components/signal/pid.hpp"

#include "components/signal/periodic.hpp"

#include <cmath>

namespace hydromech::signal {

namespace {

double TrackingTime(const core::Parameters& p) {
  if (p.Given("Tt")) {
    if (!(p.Real("Tt") > 0.0)) p.Fail("Tt", "must be positive (inf disables the anti-windup)");
    return p.Real("Tt");
  }
  const double kp = p.Real("kp"), ki = p.Real("ki"), kd = p.Real("kd");
  if (ki == 0.0) return core::kInf;  // no integrator to wind up
  const double ti = kp / ki;
  if (ti > 0.0) return kd / kp > 0.0 ? std::sqrt(ti * kd / kp) : ti;  // Astrom-Hagglund rule
  if (std::isfinite(p.Real("y_min")) || std::isfinite(p.Real("y_max"))) {
    p.Fail("Tt", "give the tracking time constant: without kp/ki > 0 there is no default");
  }
  return core::kInf;
}

}  // namespace

Pid::Pid(const core::Parameters& p)
    : Component(p),
      kp_(p.Real("kp")),
      ki_(p.Real("ki")),
      kd_(p.Real("kd")),
      Tf_(p.Given("Tf") ? p.Real("Tf") : 0.0),
      Tt_(TrackingTime(p)),
      y_min_(p.Real("y_min")),
      y_max_(p.Real("y_max")),
      I0_(p.Real("I0")),
      integrate_(ki_ != 0.0),
      derivative_(kd_ != 0.0) {
  if (derivative_ && !(Tf_ > 0.0)) p.Fail("Tf", "a derivative part (kd != 0) needs a filter time constant Tf > 0");
  if (!(y_min_ < y_max_)) p.Fail("y_max", "must be above y_min");
}

void Pid::Start(double* y, double*) const {
  y[num_ports() + kI] = I0_;
  if (derivative_) y[num_ports() + kFilter] = 0.0;
}

double Pid::OutputNominal(int) const { return LimitNominal(y_min_, y_max_); }

}  // namespace hydromech::signal
