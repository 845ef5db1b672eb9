#pragma once
// Laws shared by the hoist components (components never include each other).
#include <cmath>

#include "core/ad.hpp"
#include "core/declaration.hpp"

namespace hydromech::hoist {

/// The tread's parameters, shared by the pulley and the rigid hoist.
inline const core::RealParam kTreadMu =
    core::Real("mu_r", "1", "rope-tread friction coefficient").Default(0.25).NonNegative();
inline const core::RealParam kWrapAngle = core::Real("alpha", "rad", "wrap angle").Default(M_PI).Positive().AtMost(4.0 * M_PI);
inline const core::RealParam kTensionFloor =
    core::Real("T_floor", "N", "floor of the lower tension in the margin").Default(1.0).Positive();

/// Euler-Eytelwein slip margin of a rope on a friction pulley:
///   margin = exp(mu alpha) - T_high / T_low,  T_high = max(T1, T2), T_low = max(min(T1, T2), t_floor)
/// positive while the traction holds. T_low is floored at the small positive tension
/// t_floor: a slack (or pushing) side gives a very negative margin (-T_high / t_floor)
/// instead of a division by zero. `euler` is exp(mu alpha).
template <typename T>
T SlipMargin(const T& t1, const T& t2, double euler, double t_floor) {
  const T high = core::Max(t1, t2);
  const T low = core::Max(core::Min(t1, t2), T(t_floor));
  return euler - high / low;
}

}  // namespace hydromech::hoist
