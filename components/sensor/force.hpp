#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal force sensor, a rigid link in series between flanges a and b: s_a = s_b, and the
/// force f it transmits: through(a) = f, through(b) = -f (as Modelica's ForceSensor,
/// f = flange_a.f). f > 0 when the a side pushes the sensor (and it the b side) in +s:
/// compression for a push from a towards b. Output f [N].
class Force final : public core::Component<Force> {
 public:
  enum { kA, kB, kF };
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Force",
      .doc = "Ideal force sensor in series (rigid: s_a = s_b); output f = force the a side exerts on it in +s "
             "(= force it passes on to the b side) [N].",
      .ports = {{"a", core::Domain::kTranslational, "flange a"},
                {"b", core::Domain::kTranslational, "flange b"},
                {"f", core::Domain::kSignalOut, "transmitted force [N]"}},
      .vars = {{"force", "N", "transmitted force", 1e3}}};

  explicit Force(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& f = x.var(0);
    eq.through(kA) = f;
    eq.through(kB) = -f;
    eq.internal(0) = (x.across(kA) - x.across(kB)) / 1e-3;  // rigid, scaled to mm
    eq.output(kF) = x.in(kF) - f;
  }
  bool MayDepend(int r, int c) const override;
  double OutputNominal(int) const override { return kDeclaration.vars[0].nominal; }
};

}  // namespace hydromech::sensor
