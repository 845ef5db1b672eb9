#pragma once
#include "core/component.hpp"

namespace hydromech::hoist {

/// The balancing tail-rope loop (n ropes) hanging below both conveyances to the loop
/// depth H; +s = down, z_i0 the depth of conveyance i at s = 0:
///   W_a = n m g (H - z1_0 - s_a),  W_b = n m g (H - z2_0 - s_b)   weight below each one
///   m_end = n m ((H - z1_0) + (H - z2_0)) / 2                      the loop's mass, half
///                                                                  at each end (constant)
///   v_a = ds_a/dt, v_b = ds_b/dt
///   through(a) = m_end dv_a/dt - W_a,  through(b) = m_end dv_b/dt - W_b
/// The bend at the loop's bottom is left out; s_a + s_b = 0 (the hoist's kinematics)
/// keeps the loop's length, so its mass is constant.
class TailRope final : public core::Component<TailRope> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "bottom of conveyance 1"};
  static constexpr core::TranslationalPort kB{1, "b", "bottom of conveyance 2"};
  static constexpr core::Var kVA{0, "v_a", "m/s", "velocity of end a", 1.0};
  static constexpr core::Var kVB{1, "v_b", "m/s", "velocity of end b", 1.0};
  static inline const core::IntParam kN = core::Integer("n", "tail ropes in parallel").Default(1).AtLeast(1).AtMost(100);
  static inline const core::RealParam kM = core::Real("m", "kg/m", "mass per length of one tail rope").Positive();
  static inline const core::RealParam kH = core::Real("H", "m", "depth of the loop's bottom").Positive();
  static inline const core::RealParam kZ1 =
      core::Real("z1_0", "m", "depth of conveyance 1 at s_a = 0").NonNegative();
  static inline const core::RealParam kZ2 =
      core::Real("z2_0", "m", "depth of conveyance 2 at s_b = 0").NonNegative();
  static inline const core::RealParam kG = core::Real("g", "m/s^2", "gravity").Default(9.81).NonNegative();
  static inline const core::RealParam kV0 =
      core::Real("v0", "m/s", "start velocity of end a; end b starts at -v0 (init given)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hoist.TailRope",
      .doc = "Balancing tail-rope loop below both conveyances, +s down: weight n m g (H - z_i0 - s_i) pulls "
             "conveyance i down; the loop's mass lumped half at each end.",
      .ports = {kA, kB},
      .params = {kN, kM, kH, kZ1, kZ2, kG, kV0},
      .vars = {kVA, kVB}};

  explicit TailRope(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kVA) = x.var(kVA) - x.s_dot(kA);
    eq.internal(kVB) = x.var(kVB) - x.s_dot(kB);
    eq.force(kA) = m_end_ * x.var_dot(kVA) - weight_per_length_ * (below_a_ - x.s(kA));
    eq.force(kB) = m_end_ * x.var_dot(kVB) - weight_per_length_ * (below_b_ - x.s(kB));
  }
  void Start(core::StartValues& s) const override;
  void DeclarePattern(core::Pattern& p) const override;

 private:
  double weight_per_length_, below_a_, below_b_, m_end_, v0_;
};

}  // namespace hydromech::hoist
