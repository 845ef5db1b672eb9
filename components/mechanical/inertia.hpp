#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Rotating inertia: w = dphi/dt, J dw/dt = sum of the torques on its flange (through = J dw/dt).
class Inertia final : public core::Component<Inertia> {
 public:
  static constexpr core::RotationalPort kFlange{0, "flange", "the inertia's angle"};
  static constexpr core::Var kW{0, "w", "rad/s", "angular velocity", 1.0};
  static inline const core::RealParam kJ = core::Real("J", "kg m^2", "moment of inertia").Positive();
  static inline const core::RealParam kPhi0 = core::Real("phi0", "rad", "start angle (init given)").Default(0.0);
  static inline const core::RealParam kW0 =
      core::Real("w0", "rad/s", "start angular velocity (init given)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Inertia",
      .doc = "Rotating inertia J: w = dphi/dt, J dw/dt = sum of the torques acting on its flange.",
      .ports = {kFlange},
      .params = {kJ, kPhi0, kW0},
      .vars = {kW}};

  explicit Inertia(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kW) = x.var(kW) - x.phi_dot(kFlange);
    eq.torque(kFlange) = J_ * x.var_dot(kW);
  }
  void Start(core::StartValues& s) const override;

 private:
  double J_, phi0_, w0_;
};

}  // namespace hydromech::mechanical
