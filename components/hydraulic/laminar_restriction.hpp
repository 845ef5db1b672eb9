#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Laminar restriction q = G (p_a - p_b). G given, or Hagen-Poiseuille (2.2)
/// for a pipe of length L and diameter d: G = pi d^4 / (128 mu L).
class LaminarRestriction final : public core::Component<LaminarRestriction> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.LaminarRestriction",
      .doc = "Laminar restriction q = G (p_a - p_b); G given or from Hagen-Poiseuille "
             "dp = 128 mu L q / (pi d^4) (2.2) with the fluid's viscosity.",
      .ports = {{"a", core::Domain::kHydraulic, "inlet"}, {"b", core::Domain::kHydraulic, "outlet"}},
      .params = {{"G", "m^3/s/Pa", "conductance (alternative to L, d)", core::kRequired, 0.0, core::kInf,
                  core::ParamKind::kReal, "", true},
                 {"L", "m", "pipe length", core::kRequired, 0.0, core::kInf, core::ParamKind::kReal, "", true},
                 {"d", "m", "pipe inner diameter", core::kRequired, 0.0, core::kInf, core::ParamKind::kReal, "",
                  true}},
      .uses_fluid = true};

  explicit LaminarRestriction(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T q = G_ * (x.across(0) - x.across(1));
    eq.through(0) = q;
    eq.through(1) = -q;
  }
  double conductance() const { return G_; }

 private:
  double G_;
};

}  // namespace hydromech::hydraulic
