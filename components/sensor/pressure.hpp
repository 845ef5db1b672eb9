#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal pressure sensor: no flow (q_a = 0), output p = p_a [Pa].
class Pressure final : public core::Component<Pressure> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "measured node"};
  static constexpr core::SignalOut kP{1, "p", "pressure [Pa]"};
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Pressure",
      .doc = "Ideal pressure sensor: takes no flow, output p = pressure at a [Pa, gauge].",
      .ports = {kA, kP}};

  explicit Pressure(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(kA) = T(0.0);
    eq.output(kP) = x.out(kP) - x.p(kA);
  }
  void DeclarePattern(core::Pattern& p) const override {
    p.None(kA);
    p.Only(kP, {kA, kP});
  }
  double OutputNominal(int) const override { return core::AcrossNominal(core::Domain::kHydraulic); }
};

}  // namespace hydromech::sensor
