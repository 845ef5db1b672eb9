#pragma once
#include "core/component.hpp"

namespace hydromech::sensor {

/// Ideal position sensor: no force (f = 0), output s = position of the flange [m].
class Position final : public core::Component<Position> {
 public:
  enum { kFlange, kS };
  static inline const core::Declaration kDeclaration{
      .type = "sensor.Position",
      .doc = "Ideal position sensor: exerts no force, output s = position of the flange [m].",
      .ports = {{"flange", core::Domain::kTranslational, "measured flange"},
                {"s", core::Domain::kSignalOut, "position [m]"}}};

  explicit Position(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(kFlange) = T(0.0);
    eq.output(kS) = x.in(kS) - x.across(kFlange);
  }
  bool MayDepend(int r, int c) const override { return r == kS && (c == kFlange || c == kS); }
  double OutputNominal(int) const override { return core::AcrossNominal(core::Domain::kTranslational); }
};

}  // namespace hydromech::sensor
