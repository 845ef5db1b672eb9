#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal force sensor, a rigid link in series between flanges a and b: s_a = s_b, and the
/// force f it transmits: through(a) = f, through(b) = -f (as Modelica's ForceSensor,
/// f = flange_a.f). f > 0 when the a side pushes the sensor (and it the b side) in +s:
/// compression for a push from a towards b. Output f [N].
class Force final : public core::Component<Force> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "flange a"};
  static constexpr core::TranslationalPort kB{1, "b", "flange b"};
  static constexpr core::SignalOut kF{2, "f", "transmitted force [N]"};
  static constexpr core::Var kForce{0, "force", "N", "transmitted force", 1e3};
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Force",
      .doc = "Ideal force sensor in series (rigid: s_a = s_b); output f = force the a side exerts on it in +s "
             "(= force it passes on to the b side) [N].",
      .ports = {kA, kB, kF},
      .vars = {kForce}};

  explicit Force(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& f = x.var(kForce);
    eq.force(kA) = f;
    eq.force(kB) = -f;
    eq.internal(kForce) = (x.s(kA) - x.s(kB)) / 1e-3;  // rigid, scaled to mm
    eq.output(kF) = x.out(kF) - f;
  }
  void DeclarePattern(core::Pattern& p) const override;
  double OutputNominal(int) const override { return kForce.nominal; }
};

}  // namespace hydromech::sensor
