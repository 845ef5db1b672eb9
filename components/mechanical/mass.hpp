#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Sliding mass: v = ds/dt, m dv/dt = sum of forces on the flange (through = m dv/dt).
class Mass final : public core::Component<Mass> {
 public:
  static constexpr core::TranslationalPort kFlange{0, "flange", "the mass's position"};
  static constexpr core::Var kV{0, "v", "m/s", "velocity", 1e-2};
  static inline const core::RealParam kM = core::Real("m", "kg", "mass").Positive();
  static inline const core::RealParam kS0 = core::Real("s0", "m", "start position (init given)").Optional();
  static inline const core::RealParam kV0 = core::Real("v0", "m/s", "start velocity (init given)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Mass",
      .doc = "Sliding mass m: v = ds/dt, m dv/dt = sum of the forces acting on its flange.",
      .ports = {kFlange},
      .params = {kM, kS0, kV0},
      .vars = {kV}};

  explicit Mass(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kV) = x.var(kV) - x.s_dot(kFlange);
    eq.force(kFlange) = m_ * x.var_dot(kV);
  }
  void Start(core::StartValues& s) const override;

 private:
  double m_, s0_, v0_;
};

}  // namespace hydromech::mechanical
