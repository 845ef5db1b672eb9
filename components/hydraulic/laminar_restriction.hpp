#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Laminar restriction q = G (p_a - p_b). G given, or Hagen-Poiseuille (2.2)
/// for a pipe of length L and diameter d: G = pi d^4 / (128 mu L); one of the two
/// (the core checks the alternatives).
class LaminarRestriction final : public core::Component<LaminarRestriction> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet"};
  static inline const core::RealParam kG =
      core::Real("G", "m^3/s/Pa", "conductance (alternative to L, d)").NonNegative().Optional();
  static inline const core::RealParam kL = core::Real("L", "m", "pipe length").Positive().Optional();
  static inline const core::RealParam kD = core::Real("d", "m", "pipe inner diameter").NonNegative().Optional();
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.LaminarRestriction",
      .doc = "Laminar restriction q = G (p_a - p_b); G given or from Hagen-Poiseuille "
             "dp = 128 mu L q / (pi d^4) (2.2) with the fluid's viscosity.",
      .ports = {kA, kB},
      .params = {kG, kL, kD},
      .uses_fluid = true,
      .alternatives = {core::OneOf({{"G"}, {"L", "d"}})}};

  explicit LaminarRestriction(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T q = G_ * (x.p(kA) - x.p(kB));
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  double conductance() const { return G_; }

 private:
  double G_;
};

}  // namespace hydromech::hydraulic
