#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Linear spring between flanges a and b (Modelica convention):
///   f = c (s_b - s_a - s_rel0), through(a) = -f, through(b) = f.
class Spring final : public core::Component<Spring> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "flange a"};
  static constexpr core::TranslationalPort kB{1, "b", "flange b"};
  static inline const core::RealParam kC = core::Real("c", "N/m", "stiffness").NonNegative();
  static inline const core::RealParam kSRel0 = core::Real("s_rel0", "m", "unstretched length").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Spring",
      .doc = "Linear spring f = c (s_b - s_a - s_rel0); f > 0 in tension.",
      .ports = {kA, kB},
      .params = {kC, kSRel0}};

  explicit Spring(const core::Parameters& p) : Component(p), c_(p.Get(kC)), s_rel0_(p.Get(kSRel0)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T f = c_ * (x.s(kB) - x.s(kA) - s_rel0_);
    eq.force(kA) = -f;
    eq.force(kB) = f;
  }

 private:
  double c_, s_rel0_;
};

}  // namespace hydromech::mechanical
