#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Filtered derivative y = k s/(T s + 1) u (a deceleration from a pulley speed, T of
/// 20-50 ms): a first-order lag x of the input, the output its distance from the input,
///   T dx/dt = u - x,   y = k (u - x) / T
/// so y -> k du/dt for changes slower than T. Start: x = x0 when given; otherwise "init":
/// "steady" gives x = u (y = 0) and "init": "given" starts x at 0 (y = k u(t0)/T: give x0 =
/// u(t0) to start at rest).
class Derivative final : public core::Component<Derivative> {
 public:
  static constexpr core::SignalIn kU{0, "u", "input"};
  static constexpr core::SignalOut kY{1, "y", "filtered derivative k du/dt"};
  static constexpr core::Var kX{0, "x", "", "lagged input (filter state)", 1.0};
  static inline const core::RealParam kT = core::Real("T", "s", "filter time constant").Positive();
  static inline const core::RealParam kK = core::Real("k", "", "gain (SI of y per SI of du/dt)").Default(1.0);
  static inline const core::RealParam kX0 =
      core::Real("x0", "", "start value of the lagged input (init given; default 0)").Optional();
  static inline const core::Declaration kDeclaration{
      .type = "signal.Derivative",
      .doc = "Filtered derivative y = k s/(T s + 1) u: T dx/dt = u - x, y = k (u - x)/T.",
      .ports = {kU, kY},
      .params = {kT, kK, kX0},
      .vars = {kX}};

  explicit Derivative(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T lag = x.in(kU) - x.var(kX);
    eq.output(kY) = x.out(kY) - k_ / T_ * lag;
    eq.internal(kX) = T_ * x.var_dot(kX) - lag;
  }
  void Start(core::StartValues& s) const override { s.var(kX) = x0_; }  // NaN when not given: no opinion
  void DeclarePattern(core::Pattern& p) const override;

 private:
  double T_, k_, x0_;
};

}  // namespace hydromech::signal
