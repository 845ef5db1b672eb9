#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// PID controller in parallel form with output limits, back-calculation anti-windup
/// and a first-order filter on the derivative:
///   e = r - m,  D = kd/Tf (e - x_f),  Tf x_f' = e - x_f   (so D = kd s/(Tf s + 1) e)
///   v = kp e + I + D,  y = clamp(v, y_min, y_max)
///   I' = ki e + (y - v)/Tt                               (back-calculation, Astrom-Hagglund)
/// Internal states: I (integral part, starts at I0) and x_f (filter state, starts at 0).
/// With ki = 0 there is no integrator: I = I0 (a constant bias). With kd = 0 the filter
/// is algebraic (x_f = e) and D = 0. Tt defaults to Ti = kp/ki without and sqrt(Ti Td),
/// Td = kd/kp, with a derivative part; Tt = inf disables the anti-windup. The limits are
/// a clamp whose branches are events (modes `upper`, `lower`: each step stays on one
/// branch); the tracking term keeps I bounded while the output saturates.
/// Optional boolean input `enable` (tracking mode, for bumpless transfer): while it is
/// false (<= 0.5, a mode switched at events) the integrator does not integrate but returns
/// to its start value, tau I' = I0 - I (tau = Tt, or 1 s without anti-windup), so that an
/// outer loop waiting for its turn has a defined state (a steady state, too) and takes
/// over from I0 when enabled.
class Pid final : public core::Component<Pid> {
 public:
  static constexpr core::SignalIn kR{0, "r", "reference (set point)"};
  static constexpr core::SignalIn kM{1, "m", "measurement"};
  static constexpr core::SignalOut kY{2, "y", "controller output"};
  static constexpr core::SignalIn kEnable =
      core::SignalIn{3, "enable", "boolean: integrate while true, track I0 while false (default: always)"}.Optional();
  static constexpr core::Var kI{0, "I", "", "integral part", 1.0};
  static constexpr core::Var kFilter{1, "x_f", "", "derivative filter state (lagged error)", 1.0};
  static constexpr core::ModeId kUpper{0, "upper", "1 while the output is held at y_max"};
  static constexpr core::ModeId kLower{1, "lower", "1 while the output is held at y_min"};
  static constexpr core::ModeId kEnabled{2, "enabled", "1 while the input enable is true"};
  static inline const core::RealParam kKp = core::Real("kp", "", "proportional gain").Default(1.0);
  static inline const core::RealParam kKi = core::Real("ki", "", "integral gain [1/s]").Default(0.0);
  static inline const core::RealParam kKd = core::Real("kd", "", "derivative gain [s]").Default(0.0);
  // Tf is needed when kd != 0, Tt when kp/ki <= 0 with a finite limit: relations the constructor checks.
  static inline const core::RealParam kTf =
      core::Real("Tf", "s", "derivative filter time constant (needed when kd != 0)").Positive().Optional();
  static inline const core::RealParam kTt =
      core::Real("Tt", "s", "anti-windup tracking time constant (default Ti or sqrt(Ti Td))").Positive().Optional();
  static inline const core::RealParam kYMin = core::Real("y_min", "", "lower output limit").Default(-core::kInf);
  static inline const core::RealParam kYMax = core::Real("y_max", "", "upper output limit").Default(core::kInf);
  static inline const core::RealParam kI0 = core::Real("I0", "", "start value of the integral part").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.PID",
      .doc = "PID: y = clamp(kp e + I + D, y_min, y_max), e = r - m, I' = ki e + (y - v)/Tt "
             "(back-calculation anti-windup), D = kd s/(Tf s + 1) e.",
      .ports = {kR, kM, kY, kEnable},
      .params = {kKp, kKi, kKd, kTf, kTt, kYMin, kYMax, kI0},
      .vars = {kI, kFilter},
      .modes = {kUpper, kLower, kEnabled}};

  explicit Pid(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T e = x.in(kR) - x.in(kM);
    const T& integral = x.var(kI);
    const T& filter = x.var(kFilter);
    const T d = derivative_ ? kd_ / Tf_ * (e - filter) : T(0.0);
    const T v = kp_ * e + integral + d;
    const T y = core::Limit(x, v, y_min_, y_max_, kUpper, kLower);
    const bool enabled = !Connected(kEnable) || x.Switch(kEnabled, x.in(kEnable) - 0.5);
    eq.output(kY) = x.out(kY) - y;
    if (!integrate_) {
      eq.internal(kI) = integral - I0_;
    } else if (enabled) {
      eq.internal(kI) = x.var_dot(kI) - ki_ * e - (y - v) / Tt_;
    } else {
      eq.internal(kI) = x.var_dot(kI) - (I0_ - integral) / track_time_;
    }
    eq.internal(kFilter) = derivative_ ? Tf_ * x.var_dot(kFilter) - (e - filter) : filter - e;
  }
  void Start(core::StartValues& s) const override;
  double OutputNominal(int) const override;  // the larger finite output limit

  double tracking_time() const { return Tt_; }

 private:
  double kp_, ki_, kd_, Tf_, Tt_, y_min_, y_max_, I0_, track_time_;
  bool integrate_, derivative_;
};

}  // namespace hydromech::signal
