#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal position sensor: no force (f = 0), output s = position of the flange [m].
class Position final : public core::Component<Position> {
 public:
  static constexpr core::TranslationalPort kFlange{0, "flange", "measured flange"};
  static constexpr core::SignalOut kS{1, "s", "position [m]"};
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Position",
      .doc = "Ideal position sensor: exerts no force, output s = position of the flange [m].",
      .ports = {kFlange, kS}};

  explicit Position(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.force(kFlange) = T(0.0);
    eq.output(kS) = x.out(kS) - x.s(kFlange);
  }
  void DeclarePattern(core::Pattern& p) const override {
    p.None(kFlange);
    p.Only(kS, {kFlange, kS});
  }
  double OutputNominal(int) const override { return core::AcrossNominal(core::Domain::kTranslational); }
};

}  // namespace hydromech::sensor
