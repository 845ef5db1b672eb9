#pragma once
#include "components/hydraulic/valve_laws.hpp"  // OrificeFlow
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// hydraulic.Orifice: q = OrificeFlow(p_a - p_b, A) from a to b. The opening is the
/// area A, or pi d^2/4 for a diameter d, or the signal input `area` [m^2] when it is
/// connected (it then overrides A and d; a negative area counts as closed). One of
/// the three is required (checked when the network is built, see Start). Smooth in
/// dp, so no regularisation parameter is needed; q is C1 in the area for A > 0.
class Orifice final : public core::Component<Orifice> {
 public:
  enum { kA, kB, kArea };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Orifice",
      .doc = "Laminar-turbulent orifice (3.99), q from a to b; area A, diameter d, or the signal input area [m^2] "
             "(overrides A, d). Slope pi delta^2 Dh^3/(2 mu) at dp = 0 (3.100), turbulent limit Cd A sqrt(2|dp|/rho).",
      .ports = {{"a", core::Domain::kHydraulic, "inlet"},
                {"b", core::Domain::kHydraulic, "outlet"},
                {"area", core::Domain::kSignalIn, "opening area [m^2]", true}},
      .params = {{"A", "m^2", "opening area", core::kRequired, 0.0, core::kInf, core::ParamKind::kReal, "", true},
                 {"d", "m", "diameter (alternative to A)", core::kRequired, 0.0, core::kInf, core::ParamKind::kReal,
                  "", true},
                 {"Cd", "1", "discharge coefficient (turbulent limit)", 0.611, 0.0, 1.0},
                 {"delta", "1", "laminar flow coefficient", 0.137, 0.0, 10.0}},
      .uses_fluid = true};

  explicit Orifice(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T area = Connected(kArea) ? x.in(kArea) : T(A_);
    const T q = OrificeFlow(x.across(kA) - x.across(kB), area, rho_, mu_, Cd_, delta_);
    eq.through(kA) = q;
    eq.through(kB) = -q;
  }
  /// Fails (InputError naming the parameter) when neither A, d nor the input `area` gives
  /// the opening: connections are only known once the network is built.
  void Start(double* y, double* yp) const override;

 private:
  core::Parameters params_;  // for the deferred check in Start
  bool has_area_;
  double A_, Cd_, delta_, rho_, mu_;
};

}  // namespace hydromech::hydraulic
