#pragma once
#include "components/hydraulic/piston_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Single-acting cylinder, rigid fluid (no chamber compliance): the pressure p at port a
/// acts on area A and pushes the flange in the direction `direction` (+1: towards +s,
/// -1: towards -s, the release direction of the caliper). Power balance p q = F v:
///   force on the flange  F = direction A p      (through(flange) = -direction A p)
///   flow into port a     q = direction A ds/dt  (the swept volume, displaced oil)
class Piston final : public core::Component<Piston> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "pressure port"};
  static constexpr core::TranslationalPort kFlange{1, "flange", "piston rod"};
  static inline const core::RealParam kArea = piston::kArea;
  static inline const core::IntParam kDirection = piston::kDirection;
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Piston",
      .doc = "Single-acting piston, no chamber compliance: force direction A p on the flange (direction = +1: "
             "towards +s, -1: towards -s; through(flange) = -direction A p) and flow into the port "
             "q = direction A ds/dt, so that p q equals the mechanical power F ds/dt.",
      .ports = {kA, kFlange},
      .params = {kArea, kDirection}};

  explicit Piston(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    piston::Displacement(signed_area_, kA, kFlange, x, eq);
  }

 private:
  double signed_area_;
};

}  // namespace hydromech::hydraulic
