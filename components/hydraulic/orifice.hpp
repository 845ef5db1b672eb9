#pragma once
#include "components/hydraulic/valve_laws.hpp"  // OrificeFlow
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// hydraulic.Orifice: q = OrificeFlow(p_a - p_b, A) from a to b (3.99). The opening is
/// the area A, or pi d^2/4 for a diameter d, or the signal input `area` [m^2] when it is
/// connected (a negative area counts as closed); exactly one of the three (the core
/// checks the alternatives). Smooth in dp, so no regularisation parameter is needed;
/// q is C1 in the area for A > 0.
class Orifice final : public core::Component<Orifice> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet"};
  static constexpr core::SignalIn kArea = core::SignalIn{2, "area", "opening area [m^2]"}.Optional();
  static inline const core::RealParam kAreaParam = core::Real("A", "m^2", "opening area").Positive().Optional();
  static inline const core::RealParam kD = core::Real("d", "m", "diameter (alternative to A)").Positive().Optional();
  static inline const core::RealParam kCd =
      core::Real("Cd", "1", "discharge coefficient (turbulent limit)").Default(0.611).Positive().AtMost(1.0);
  static inline const core::RealParam kDelta =
      core::Real("delta", "1", "laminar flow coefficient").Default(0.137).Positive().AtMost(10.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Orifice",
      .doc = "Laminar-turbulent orifice (3.99), q from a to b; opening: area A, diameter d, or the signal input area [m^2]. "
             "Slope pi delta^2 Dh^3/(2 mu) at dp = 0 (3.100), turbulent limit Cd A sqrt(2|dp|/rho).",
      .ports = {kA, kB, kArea},
      .params = {kAreaParam, kD, kCd, kDelta},
      .uses_fluid = true,
      .alternatives = {core::OneOf({{"A"}, {"d"}, {"area"}})}};

  explicit Orifice(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T area = Connected(kArea) ? x.in(kArea) : T(A_);
    const T q = OrificeFlow(x.p(kA) - x.p(kB), area, rho_, mu_, Cd_, delta_);
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }

 private:
  double A_, Cd_, delta_, rho_, mu_;
};

}  // namespace hydromech::hydraulic
