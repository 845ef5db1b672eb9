#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Single-acting cylinder, rigid fluid (no chamber compliance): the pressure p at port a
/// acts on area A and pushes the flange in the direction `direction` (+1: towards +s,
/// -1: towards -s, the release direction of the caliper). Power balance p q = F v:
///   force on the flange  F = direction A p      (through(flange) = -direction A p)
///   flow into port a     q = direction A ds/dt  (the swept volume, displaced oil)
class Piston final : public core::Component<Piston> {
 public:
  enum { kA, kFlange };
  static inline const core::ParamDecl kArea{"A", "m^2", "piston area", core::kRequired, 0.0};
  static inline const core::ParamDecl kDirection{
      "direction", "1", "+1: pressure pushes the flange towards +s, -1: towards -s", 1.0, -1.0, 1.0};
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Piston",
      .doc = "Single-acting piston, no chamber compliance: force direction A p on the flange (direction = +1: "
             "towards +s, -1: towards -s; through(flange) = -direction A p) and flow into the port "
             "q = direction A ds/dt, so that p q equals the mechanical power F ds/dt.",
      .ports = {{"a", core::Domain::kHydraulic, "pressure port"},
                {"flange", core::Domain::kTranslational, "piston rod"}},
      .params = {kArea, kDirection}};

  explicit Piston(const core::Parameters& p);

  /// The displacement part shared with Chamber: force on the flange and swept flow.
  template <typename T>
  static void Displacement(double signed_area, const core::Locals<T>& x, core::Equations<T>& eq) {
    eq.through(kA) = signed_area * x.across_dot(kFlange);
    eq.through(kFlange) = -signed_area * x.across(kA);
  }
  /// direction * A from the parameters kArea and kDirection, checked.
  static double SignedArea(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    Displacement(signed_area_, x, eq);
  }

 private:
  double signed_area_;
};

}  // namespace hydromech::hydraulic
