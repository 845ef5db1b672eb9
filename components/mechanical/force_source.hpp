#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Force source pushing its flange in +s: through = -F (F from the signal input when connected).
class ForceSource final : public core::Component<ForceSource> {
 public:
  static constexpr core::TranslationalPort kFlange{0, "flange", "where the force acts"};
  static constexpr core::SignalIn kIn = core::SignalIn{1, "F_in", "force [N]"}.Optional();
  static inline const core::RealParam kF = core::Real("F", "N", "force when F_in is not connected").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.ForceSource",
      .doc = "Force F on the flange in the +s direction; F from the signal input F_in [N] when connected.",
      .ports = {kFlange, kIn},
      .params = {kF}};

  explicit ForceSource(const core::Parameters& p) : Component(p), F_(p.Get(kF)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.force(kFlange) = -(Connected(kIn) ? x.in(kIn) : T(F_));
  }

 private:
  double F_;
};

}  // namespace hydromech::mechanical
