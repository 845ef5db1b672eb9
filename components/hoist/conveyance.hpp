#pragma once
#include "core/component.hpp"

namespace hydromech::hoist {

/// A skip or cage with its payload on the rope's lower end; +s = down, gravity in +s:
///   v = ds/dt,  through(rope) = (M + payload) (dv/dt - g)
/// (the rope holds it up: through < 0 at rest).
class Conveyance final : public core::Component<Conveyance> {
 public:
  static constexpr core::TranslationalPort kRope{0, "rope", "where the head and tail ropes hang"};
  static constexpr core::Var kV{0, "v", "m/s", "velocity, down positive", 1.0};
  static inline const core::RealParam kM = core::Real("M", "kg", "empty mass of the skip or cage").Positive();
  static inline const core::RealParam kPayload = core::Real("payload", "kg", "payload").Default(0.0).NonNegative();
  static inline const core::RealParam kG = core::Real("g", "m/s^2", "gravity").Default(9.81).NonNegative();
  static inline const core::RealParam kV0 =
      core::Real("v0", "m/s", "start velocity, down positive (init given)").Default(0.0);
  static inline const core::RealParam kS0 = core::Real("s0", "m", "start position (init given)").Optional();
  static inline const core::Declaration kDeclaration{
      .type = "hoist.Conveyance",
      .doc = "Skip or cage with payload, +s down: v = ds/dt, (M + payload) dv/dt = (M + payload) g + rope forces.",
      .ports = {kRope},
      .params = {kM, kPayload, kG, kV0, kS0},
      .vars = {kV}};

  explicit Conveyance(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kV) = x.var(kV) - x.s_dot(kRope);
    eq.force(kRope) = mass_ * (x.var_dot(kV) - g_);
  }
  void Start(core::StartValues& s) const override;

 private:
  double mass_, g_, v0_, s0_;
};

}  // namespace hydromech::hoist
