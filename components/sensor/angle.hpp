#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal angle sensor: no torque (tau = 0), output phi = angle of the flange [rad].
class Angle final : public core::Component<Angle> {
 public:
  static constexpr core::RotationalPort kFlange{0, "flange", "measured flange"};
  static constexpr core::SignalOut kPhi{1, "phi", "angle [rad]"};
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Angle",
      .doc = "Ideal angle sensor: exerts no torque, output phi = angle of the flange [rad].",
      .ports = {kFlange, kPhi}};

  explicit Angle(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.torque(kFlange) = T(0.0);
    eq.output(kPhi) = x.out(kPhi) - x.phi(kFlange);
  }
  void DeclarePattern(core::Pattern& p) const override {
    p.None(kFlange);
    p.Only(kPhi, {kFlange, kPhi});
  }
  double OutputNominal(int) const override { return core::AcrossNominal(core::Domain::kRotational); }
};

}  // namespace hydromech::sensor
