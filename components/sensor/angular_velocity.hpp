#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal angular velocity sensor (an encoder): no torque (tau = 0), output
/// w = dphi/dt of the flange [rad/s].
class AngularVelocity final : public core::Component<AngularVelocity> {
 public:
  static constexpr core::RotationalPort kFlange{0, "flange", "measured flange"};
  static constexpr core::SignalOut kW{1, "w", "angular velocity [rad/s]"};
  static inline const core::Declaration kDeclaration{
      .type = "sensor.AngularVelocity",
      .doc = "Ideal angular velocity sensor: exerts no torque, output w = dphi/dt of the flange [rad/s].",
      .ports = {kFlange, kW}};

  explicit AngularVelocity(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.torque(kFlange) = T(0.0);
    eq.output(kW) = x.out(kW) - x.phi_dot(kFlange);
  }
  void DeclarePattern(core::Pattern& p) const override {
    p.None(kFlange);
    p.Only(kW, {kFlange, kW});
  }
};

}  // namespace hydromech::sensor
