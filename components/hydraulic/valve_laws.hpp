#pragma once
// Laws shared by the orifice, the valves, the accumulator and the pump: the
// laminar-turbulent orifice flow (3.99) and the smoothing primitives (C1: value and
// slope continuous), each written once for double and core::Jet; and the parameter
// and mode handles the valves share (namespace valve).
#include <cmath>

#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Laminar-turbulent orifice (3.93-3.99): dp = xi rho q^2 / (2 A^2), xi = k1/Re + k2,
/// k1 = 1/delta^2, k2 = 1/Cd^2, Re = rho q Dh / (mu A), Dh = sqrt(4 A / pi). Solved for q (3.99)
/// in the cancellation-free form
///   q = pi Dh^3 dp / ( sqrt(mu^2 k1^2 + 8 k2 rho Dh^2 |dp|) + k1 mu ),
/// smooth through dp = 0 with slope pi delta^2 Dh^3 / (2 mu) (3.100), turbulent
/// limit q = Cd A sqrt(2 |dp| / rho) (3.89).
template <typename T>
T OrificeFlow(const T& dp, const T& area, double rho, double mu, double Cd, double delta) {
  const double k1 = 1.0 / (delta * delta);
  const double k2 = 1.0 / (Cd * Cd);
  const T a = area < 0.0 ? T(0.0) : area;
  const T dh = sqrt(4.0 / 3.14159265358979323846 * a);
  return 3.14159265358979323846 * dh * dh * dh * dp /
         (sqrt(mu * mu * k1 * k1 + 8.0 * k2 * rho * dh * dh * abs(dp)) + k1 * mu);
}

/// The same law solved for the drop: dp = 2 k1 mu q / (pi Dh^3) + 8 k2 rho q |q| / (pi^2 Dh^4),
/// the laminar term (xi = k1/Re) plus the turbulent one (xi = k2) of 3.93-3.98, which
/// OrificeFlow inverts exactly. Linear plus quadratic in q: smooth and with a slope of at least
/// 2 k1 mu / (pi Dh^3) everywhere, where the flow's slope in dp falls like 1/sqrt(dp).
/// The area must be positive.
template <typename T>
T OrificeDrop(const T& q, const T& area, double rho, double mu, double Cd, double delta) {
  constexpr double kPi = 3.14159265358979323846;
  const double k1 = 1.0 / (delta * delta);
  const double k2 = 1.0 / (Cd * Cd);
  const T dh = sqrt(4.0 / kPi * area);
  const T dh3 = dh * dh * dh;
  return 2.0 * k1 * mu * q / (kPi * dh3) + 8.0 * k2 * rho * q * abs(q) / (kPi * kPi * dh3 * dh);
}

/// Simscape R2023a "Numerical Smoothing" of a normalised opening X (docs/hydraulic-laws.md):
/// the unique C1 quadratic-linear-quadratic blend of the clamp to [0, 1] with
/// smoothing factor f in (0, 1] (f = 0: the plain clamp):
///   0                               X < 0
///   2/(2f - f^2) X^2                0 <= X < f/2
///   2/(2 - f) X + f/(2f - 4)        f/2 <= X < 1 - f/2
///   1 - 2/(2f - f^2) (1 - X)^2      1 - f/2 <= X < 1
///   1                               X >= 1
template <typename T>
T SmoothUnitClamp(const T& x, double f) {
  if (x <= 0.0) return T(0.0);
  if (x >= 1.0) return T(1.0);
  if (f <= 0.0) return x;
  const double c = 2.0 / (2.0 * f - f * f);
  if (x < 0.5 * f) return c * x * x;
  if (x < 1.0 - 0.5 * f) return 2.0 / (2.0 - f) * x + f / (2.0 * f - 4.0);
  const T r = 1.0 - x;
  return 1.0 - c * r * r;
}

/// C1 one-sided penalty of a penetration d (docs/hydraulic-laws.md): exactly zero for d <= 0,
/// K d^2 / (2 delta) on (0, delta), K (d - delta/2) beyond.
template <typename T>
T StopPenalty(const T& d, double K, double delta) {
  if (d <= 0.0) return T(0.0);
  if (d < delta) return K * d * d / (2.0 * delta);
  return K * (d - 0.5 * delta);
}

/// A one-sided stop on a penetration d: with delta > 0 the C1 StopPenalty (no event); with
/// delta = 0 the exact K max(d, 0), contact being mode `contact` of the component (closes
/// where d rises through 0, opens where it falls through 0; docs/events.md).
template <typename T>
T StopForce(const core::Locals<T>& x, const T& d, double K, double delta, core::ModeId contact) {
  if (delta > 0.0) return StopPenalty(d, K, delta);
  return x.Switch(contact, d) ? K * d : T(0.0);
}

/// C1 positive part that is exact outside (0, delta): 0 for x <= 0,
/// 2 x^2/delta - x^3/delta^2 on (0, delta), x beyond. 0 <= result <= x.
template <typename T>
T SmoothPositive(const T& x, double delta) {
  if (x <= 0.0) return T(0.0);
  if (x >= delta) return x;
  return x * x * (2.0 / delta - x / (delta * delta));
}

/// The positive part of v beside a stop on -v (StopForce(x, -v, K, delta, stop)): with
/// delta > 0 the C1 SmoothPositive; with delta = 0 the exact max(v, 0), its branch held by
/// the stop's mode `stop` (1 while v < 0).
template <typename T>
T PositivePart(const core::Locals<T>& x, const T& v, double delta, core::ModeId stop) {
  if (delta > 0.0) return SmoothPositive(v, delta);
  return x.Mode(stop, v <= 0.0) != 0.0 ? T(0.0) : v;
}

/// Valve area between leakage and full opening for a normalised opening (docs/hydraulic-laws.md):
/// A = A_leak + (A_max - A_leak) X_s.
template <typename T>
T ValveArea(const T& opening, double a_leak, double a_max, double f) {
  return a_leak + (a_max - a_leak) * SmoothUnitClamp(opening, f);
}

/// The same with f = 0 as events: the exact clamp of the opening to [0, 1], the seat
/// (opening <= 0) and the full opening (>= 1) being modes `seated`, `full` of the
/// component (docs/events.md). f > 0: the C1 smoothing, no event.
template <typename T>
T ValveArea(const core::Locals<T>& x, const T& opening, double a_leak, double a_max, double f, core::ModeId full,
            core::ModeId seated) {
  if (f > 0.0) return ValveArea(opening, a_leak, a_max, f);
  return a_leak + (a_max - a_leak) * core::Limit(x, opening, 0.0, 1.0, full, seated);
}

/// Orifice area that passes flow q at pressure drop dp according to OrificeFlow
/// (bisection on the monotone law; for sizing valves from catalogue flows).
double AreaForFlow(double q, double dp, double rho, double mu, double Cd, double delta);

/// The flow law of every valve: OrificeFlow (3.99) with Cd, delta and the fluid's rho, mu.
struct FlowLaw {
  double rho = 876.0, mu = 0.04, cd = 0.611, delta = 0.137;
  template <typename T>
  T operator()(const T& dp, const T& area) const {
    return OrificeFlow(dp, area, rho, mu, cd, delta);
  }
  template <typename T>
  T Drop(const T& q, const T& area) const {
    return OrificeDrop(q, area, rho, mu, cd, delta);
  }
  double AreaFor(double q, double dp) const { return AreaForFlow(q, dp, rho, mu, cd, delta); }
};

/// Parameters and modes shared by the valves: each valve copies the handles it uses into
/// its own (`static inline const core::RealParam kCd = valve::kCd;`) and lists them in its
/// declaration. The full-open area is one of A_max, d (A = pi d^2/4) or q_nom (the flow at
/// the full-open pressure drop; each valve declares its own q_nom, whose doc names that drop).
namespace valve {
inline const core::RealParam kCd =
    core::Real("Cd", "1", "discharge coefficient (turbulent limit of 3.99)").Default(0.611).Positive().AtMost(1.0);
inline const core::RealParam kDelta =
    core::Real("delta", "1", "laminar flow coefficient of 3.99").Default(0.137).Positive().AtMost(10.0);
/// "f", the smoothing factor of the opening (docs/hydraulic-laws.md); 0: the exact clamp with events.
inline const core::RealParam kSmoothing =
    core::Real("f", "1", "smoothing factor of the opening (docs/hydraulic-laws.md); 0: the exact clamp, its ends events")
        .Default(0.01)
        .NonNegative()
        .AtMost(1.0);
inline const core::RealParam kMaxArea = core::Real("A_max", "m^2", "full-open area").Positive().Optional();
inline const core::RealParam kDiameter =
    core::Real("d", "m", "full-open diameter (alternative to A_max)").Positive().Optional();
inline const core::RealParam kLeakArea =
    core::Real("A_leak", "m^2", "leakage area when closed; default 1e-6 A_max").Positive().Optional();
/// Exactly one of A_max, d or q_nom.
inline const core::Alternatives kMaxAreaChoice = core::OneOf({{"A_max"}, {"d"}, {"q_nom"}});
/// The modes of a valve whose opening is clamped by events (ValveArea with f = 0).
inline constexpr core::ModeId kFull{0, "full", "1 while fully open (f = 0: the exact clamp)"};
inline constexpr core::ModeId kSeated{1, "seated", "1 while on the seat (f = 0: the exact clamp)"};
}  // namespace valve

/// Reads Cd and delta (valve::kCd, valve::kDelta) and the instance's fluid.
FlowLaw ReadFlowLaw(const core::Parameters& p);

/// Full-open area from the one of A_max, d (A = pi d^2/4) or q_nom (the flow at the
/// pressure drop dp_nom through the full opening) that is given (valve::kMaxAreaChoice).
/// Fails naming q_nom when dp_nom is not positive.
double ReadMaxArea(const core::Parameters& p, const FlowLaw& law, const core::RealParam& q_nom, double dp_nom);
/// The leakage area a_leak if given, otherwise rel * a_max; checked against a_max.
double ReadLeakArea(const core::Parameters& p, const core::RealParam& a_leak, double a_max, double rel = 1e-6);

/// Pressure-opened valve (relief and check valve, docs/hydraulic-laws.md; Simscape linear parameterisation):
///   p_ctrl = p_a - p_b (or p_a, gauge), X = (p_ctrl - p_crack)/p_range,
///   A = A_leak + (A_max - A_leak) X_s,   q = OrificeFlow(p_a - p_b, A).
struct PressureOpenedOrifice {
  FlowLaw law;
  double a_max = 0.0, a_leak = 0.0, f = 0.01, p_range = 1e5;
  bool gauge = false;
  template <typename T>
  T Area(const T& p_a, const T& p_b, const T& p_crack) const {
    const T ctrl = gauge ? p_a : p_a - p_b;
    return ValveArea((ctrl - p_crack) / p_range, a_leak, a_max, f);
  }
  template <typename T>
  T Flow(const T& p_a, const T& p_b, const T& p_crack) const {
    return law(p_a - p_b, Area(p_a, p_b, p_crack));
  }
  /// With the component's opening modes (valve::kFull, valve::kSeated): events when f = 0.
  template <typename T>
  T Flow(const core::Locals<T>& x, const T& p_a, const T& p_b, const T& p_crack) const {
    const T ctrl = gauge ? p_a : p_a - p_b;
    return law(p_a - p_b, ValveArea(x, (ctrl - p_crack) / p_range, a_leak, a_max, f, valve::kFull, valve::kSeated));
  }
};

}  // namespace hydromech::hydraulic
