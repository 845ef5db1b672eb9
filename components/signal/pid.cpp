#include "components/signal/pid.hpp"

#include "components/signal/periodic.hpp"

#include <cmath>

namespace hydromech::signal {

namespace {

double TrackingTime(const core::Parameters& p) {
  if (p.Given(Pid::kTt)) return p.Get(Pid::kTt);
  const double kp = p.Get(Pid::kKp), ki = p.Get(Pid::kKi), kd = p.Get(Pid::kKd);
  if (ki == 0.0) return core::kInf;  // no integrator to wind up
  const double ti = kp / ki;
  if (ti > 0.0) return kd / kp > 0.0 ? std::sqrt(ti * kd / kp) : ti;  // Astrom-Hagglund rule
  if (std::isfinite(p.Get(Pid::kYMin)) || std::isfinite(p.Get(Pid::kYMax))) {
    p.Fail(Pid::kTt, "give the tracking time constant: without kp/ki > 0 there is no default");
  }
  return core::kInf;
}

}  // namespace

Pid::Pid(const core::Parameters& p)
    : Component(p),
      kp_(p.Get(kKp)),
      ki_(p.Get(kKi)),
      kd_(p.Get(kKd)),
      Tf_(p.GetOr(kTf, 0.0)),
      Tt_(TrackingTime(p)),
      y_min_(p.Get(kYMin)),
      y_max_(p.Get(kYMax)),
      I0_(p.Get(kI0)),
      track_time_(std::isfinite(Tt_) ? Tt_ : 1.0),
      integrate_(ki_ != 0.0),
      derivative_(kd_ != 0.0) {
  if (derivative_ && !p.Given(kTf)) p.Fail(kTf, "a derivative part (kd != 0) needs a filter time constant Tf > 0");
  if (!(y_min_ < y_max_)) p.Fail(kYMax, "must be above y_min");
}

void Pid::Start(core::StartValues& s) const {
  s.var(kI) = I0_;
  if (derivative_) s.var(kFilter) = 0.0;
}

double Pid::OutputNominal(int) const { return LimitNominal(y_min_, y_max_); }

}  // namespace hydromech::signal
