#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Linear damper f = d (v_b - v_a).
class Damper final : public core::Component<Damper> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "flange a"};
  static constexpr core::TranslationalPort kB{1, "b", "flange b"};
  static inline const core::RealParam kD = core::Real("d", "N s/m", "damping coefficient").NonNegative();
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Damper",
      .doc = "Linear damper f = d (ds_b/dt - ds_a/dt).",
      .ports = {kA, kB},
      .params = {kD}};

  explicit Damper(const core::Parameters& p) : Component(p), d_(p.Get(kD)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T f = d_ * (x.s_dot(kB) - x.s_dot(kA));
    eq.force(kA) = -f;
    eq.force(kB) = f;
  }

 private:
  double d_;
};

}  // namespace hydromech::mechanical
