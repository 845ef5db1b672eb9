#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Ideal pressure source: p_a = P, or p_a = u when the signal input is connected.
///   internal q: flow delivered into the network, through(a) = -q.
/// Ports: a (hydraulic), p_in (optional signal input [Pa]).
class PressureSource final : public core::Component<PressureSource> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "outlet"};
  static constexpr core::SignalIn kIn = core::SignalIn{1, "p_in", "pressure set point [Pa]"}.Optional();
  static constexpr core::Var kQ{0, "q", "m^3/s", "flow delivered into port a", 1e-4};
  static inline const core::RealParam kP =
      core::Real("p", "Pa", "pressure (gauge) when p_in is not connected").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.PressureSource",
      .doc = "Ideal pressure source: p_a = p (or the signal input p_in [Pa] when connected). "
             "Delivers whatever flow q the network takes.",
      .ports = {kA, kIn},
      .params = {kP},
      .vars = {kQ}};

  explicit PressureSource(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T target = Connected(kIn) ? x.in(kIn) : T(p_);
    eq.internal(kQ) = (x.p(kA) - target) / 1e5;  // scaled to bar
    eq.flow(kA) = -x.var(kQ);
  }
  void Start(core::StartValues& s) const override;
  // The pressure equation reads p_a (and p_in); the port's flow is q.
  void DeclarePattern(core::Pattern& p) const override;

 private:
  double p_;
};

}  // namespace hydromech::hydraulic
