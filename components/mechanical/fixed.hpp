#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Fixed flange: s = s0; the reaction force f is an internal unknown, through = -f.
class Fixed final : public core::Component<Fixed> {
 public:
  static constexpr core::TranslationalPort kFlange{0, "flange", "the fixed point"};
  static constexpr core::Var kReaction{0, "f", "N", "reaction force on the flange", 1e3};
  static inline const core::RealParam kS0 = core::Real("s0", "m", "position").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Fixed",
      .doc = "Fixed flange at position s0; delivers the reaction force f.",
      .ports = {kFlange},
      .params = {kS0},
      .vars = {kReaction}};

  explicit Fixed(const core::Parameters& p) : Component(p), s0_(p.Get(kS0)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kReaction) = (x.s(kFlange) - s0_) / 1e-3;  // scaled to mm
    eq.force(kFlange) = -x.var(kReaction);
  }
  void Start(core::StartValues& s) const override { s.s(kFlange) = s0_; }
  // The position equation reads s only; the reaction is f only.
  void DeclarePattern(core::Pattern& p) const override {
    p.Only(kFlange, {kReaction});
    p.Only(kReaction, {kFlange});
  }

 private:
  double s0_;
};

}  // namespace hydromech::mechanical
