#pragma once
// What the piston and the chamber share: the area and direction parameters and the
// displacement law (force on the flange, swept flow), written once.
#include "core/component.hpp"

namespace hydromech::hydraulic {

namespace piston {
inline const core::RealParam kArea = core::Real("A", "m^2", "piston area").NonNegative();
/// A whole number in [-1, 1]; 0 is rejected by SignedArea.
inline const core::IntParam kDirection =
    core::Integer("direction", "+1: pressure pushes the flange towards +s, -1: towards -s")
        .Default(1)
        .AtLeast(-1)
        .AtMost(1);

/// direction * A from the parameters kArea and kDirection; fails naming direction for 0.
inline double SignedArea(const core::Parameters& p) {
  const int direction = p.Get(kDirection);
  if (direction == 0) p.Fail(kDirection, "must be -1 or +1");
  return direction * p.Get(kArea);
}

/// The displacement part of a piston with the signed area direction * A: the force
/// direction A p on the flange (through(flange) = -direction A p) and the swept flow
/// q = direction A ds/dt into the port, so that p q = F ds/dt.
template <typename T>
void Displacement(double signed_area, core::HydraulicPort a, core::TranslationalPort flange, const core::Locals<T>& x,
                  core::Equations<T>& eq) {
  eq.flow(a) = signed_area * x.s_dot(flange);
  eq.force(flange) = -signed_area * x.p(a);
}
}  // namespace piston

}  // namespace hydromech::hydraulic
