#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal pressure sensor: no flow (q_a = 0), output p = p_a [Pa].
class Pressure final : public core::Component<Pressure> {
 public:
  enum { kA, kP };
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Pressure",
      .doc = "Ideal pressure sensor: takes no flow, output p = pressure at a [Pa, gauge].",
      .ports = {{"a", core::Domain::kHydraulic, "measured node"},
                {"p", core::Domain::kSignalOut, "pressure [Pa]"}}};

  explicit Pressure(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(kA) = T(0.0);
    eq.output(kP) = x.in(kP) - x.across(kA);
  }
  bool MayDepend(int r, int c) const override { return r == kP && (c == kA || c == kP); }
  double OutputNominal(int) const override { return core::AcrossNominal(core::Domain::kHydraulic); }
};

}  // namespace hydromech::sensor
