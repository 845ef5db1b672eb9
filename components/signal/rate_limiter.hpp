#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Rate limiter: y follows u with -falling <= dy/dt <= rate. Close to u (within the band
/// rate tau above, falling tau below) y is a first-order lag of u with the short time
/// constant tau; beyond, it ramps at the limit:
///   tau dx/dt = clamp(u - x, -falling tau, rate tau),   y = x
/// The clamp's ends are events (modes `rising`, `falling`: core::Limit), so after a step
/// of u the output ramps at exactly the limit until it is within the band, then approaches
/// u with exp(-t/tau); an input slower than the limits is followed with the lag tau
/// (tau du/dt behind it). Start: x = y0 when given; "init": "steady" gives x = u.
class RateLimiter final : public core::Component<RateLimiter> {
 public:
  static constexpr core::SignalIn kU{0, "u", "input"};
  static constexpr core::SignalOut kY{1, "y", "rate-limited input"};
  static constexpr core::Var kX{0, "x", "", "the limited signal (y = x)", 1.0};
  static constexpr core::ModeId kRising{0, "rising", "1 while y rises at the limit `rate`"};
  static constexpr core::ModeId kFalling{1, "falling", "1 while y falls at the limit `falling`"};
  static inline const core::RealParam kRate =
      core::Real("rate", "", "largest rise of y per second (SI of u per s)").Positive();
  static inline const core::RealParam kFallingRate =
      core::Real("falling", "", "largest fall of y per second (default: rate)").Positive().Optional();
  static inline const core::RealParam kTau =
      core::Real("tau", "s", "time constant of the approach to u within the band").Default(1e-3).Positive();
  static inline const core::RealParam kY0 =
      core::Real("y0", "", "start value of y (init given; default 0)").Optional();
  static inline const core::Declaration kDeclaration{
      .type = "signal.RateLimiter",
      .doc = "Rate limiter: tau dx/dt = clamp(u - x, -falling tau, rate tau), y = x: ramps at the limits "
             "(events), a lag tau within the band.",
      .ports = {kU, kY},
      .params = {kRate, kFallingRate, kTau, kY0},
      .vars = {kX},
      .modes = {kRising, kFalling}};

  explicit RateLimiter(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& y = x.var(kX);
    const T step = core::Limit(x, x.in(kU) - y, -falling_ * tau_, rate_ * tau_, kRising, kFalling);
    eq.output(kY) = x.out(kY) - y;
    eq.internal(kX) = tau_ * x.var_dot(kX) - step;
  }
  void Start(core::StartValues& s) const override { s.var(kX) = y0_; }  // NaN when not given: no opinion
  void DeclarePattern(core::Pattern& p) const override;

 private:
  double rate_, falling_, tau_, y0_;
};

}  // namespace hydromech::signal
