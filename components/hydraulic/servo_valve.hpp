#pragma once
#include <string>

#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Opening areas of the critical-centre 4-way spool with radial-clearance leakage
/// (3.119, 3.120; erratum 1 for the return path), normalised spool position x, area
/// gradient w, minimum opening x0 > 0, leakage coefficient k >= 0:
///   A_SA = w (x0 + x)          x >= 0;   w x0^2 / (x0 - k x)   x < 0    (P -> A)
///   A_AT = w x0^2 / (x0 + k x) x >= 0;   w (x0 - x)            x < 0    (A -> T)
///   A_PB = A_AT, A_BT = A_SA, and A_AT(x) = A_SA(-x).
/// Positive for every x and continuous at x = 0 (w x0), but the slope jumps there from
/// w k to w. Regularisation: for |x| < eps the right (x >= 0) and left branches R, L are
/// blended with the C1 smoothstep H(s) = 1/2 + s (3 - s^2)/4, s = x/eps: A = L + (R - L) H,
/// both branches being smooth and positive there (eps < x0/2, k eps < x0/2). The area is then
/// C1 (slope w (1+k)/2 at x = 0, so a Newton step from the centred spool is a descent
/// direction in either sense), exact outside |x| < eps and at x = 0, and off by at most
/// about 0.09 w |1-k| eps inside. eps = 0 gives the printed piecewise law.
template <typename T>
T ServoSupplyArea(const T& x, double w, double x0, double k, double eps) {
  const auto right = [&] { return w * (x0 + x); };
  const auto left = [&] { return w * x0 * x0 / (x0 - k * x); };
  if (eps > 0.0 && x > -eps && x < eps) {
    const T s = x / eps;
    const T h = 0.5 + 0.25 * s * (3.0 - s * s);
    const T l = left();
    return l + (right() - l) * h;
  }
  return x >= 0.0 ? right() : left();
}

/// One branch of ServoSupplyArea: the x >= 0 law (right) or the x < 0 law, each
/// continued smoothly across x = 0 (the event branch held through a step).
template <typename T>
T ServoSupplyAreaBranch(const T& x, double w, double x0, double k, bool right) {
  return right ? T(w * (x0 + x)) : T(w * x0 * x0 / (x0 - k * x));
}

template <typename T>
struct SpoolAreas {
  T sa;  // P -> A, equal to B -> T
  T at;  // A -> T, equal to P -> B
};

template <typename T>
SpoolAreas<T> ServoSpoolAreas(const T& x, double w, double x0, double k, double eps = 0.0) {
  return {ServoSupplyArea(x, w, x0, k, eps), ServoSupplyArea(T(-x), w, x0, k, eps)};
}

/// Leakage coefficient from the blocked-port pressure ratio r = (PA(x0) - PR)/(PS - PR)
/// measured at x = x0 (4.10, 4.11): k = sqrt(r/(1-r))/2 - 1; positive only for r > 0.8 (4.12).
double ServoLeakageCoefficient(double r);

/// hydraulic.ServoValve: 4-way critical-centre servo valve (thesis section 3.3.1,
/// with the thesis's errata as docs/validation.md lists them).
///
/// Static part: the four paths of the Wheatstone bridge are laminar-turbulent orifices
/// (OrificeFlow, 3.99) with Dh = sqrt(4A/pi) (3.167l-m) and the areas of ServoSpoolAreas:
///   Q_SA = Q(p_P - p_A, A_SA), Q_AT = Q(p_A - p_T, A_AT), Q_PB = Q(p_P - p_B, A_PB),
///   Q_BT = Q(p_B - p_T, A_BT). Port flows (3.114), through = into the valve:
///   q_P = Q_SA + Q_PB, q_T = -(Q_AT + Q_BT), q_A = -(Q_SA - Q_AT), q_B = -(Q_PB - Q_BT).
/// x > 0 opens P -> A and B -> T.
///
/// Dynamic part (3.129, 3.167b): x'' = -w0^2 x - 2 zeta w0 x' + w0^2 (u + u0), u the
/// normalised input current I/I_rated; internal states x_spool, v_spool; the output x
/// is the spool position.
///
/// Parameterisation (each pair: give exactly one; the core checks the alternatives):
///   w directly, or from the rating (4.2-4.7): w = sqrt(2) Q_rated (I_rated/I_lin) /
///     (Cd sqrt(2/rho) sqrt(dp_rated)), Q_rated measured with the actuator ports
///     short-circuited at dp_rated across the valve (70 bar by convention), I_lin the
///     linearised rated current I*_rated; so x = 1 at I_rated on the linearised curve.
///   x0 directly, or from the null leakage QS0 at supply-return pressure dp_QS0 (4.8):
///     x0 = QS0 / (sqrt(2) Cd sqrt(2/rho) w sqrt(dp_QS0)), (3.127) at x = 0.
///   k directly, or PA_x0 = (PA(x0) - PR)/(PS - PR) with blocked ports (4.11, > 0.8 by 4.12).
/// The kink of the areas at x = 0 (slope w k -> w) is exact by default: an event (mode
/// `open_A`, x > 0, holds one branch of each area through a step). x_smooth > 0 blends the
/// branches C1 over |x| < x_smooth instead (ServoSupplyArea; 1e-4 was the default before
/// the events), no event.
/// An actuator port left unconnected (port B of the reduced system, plugged) has the dead
/// volume V_blocked (default 1 cm^3): q += V_blocked/beta_e(p) dp/dt there. Its pressure is
/// then a state instead of an algebraic balance between a wide and a nearly closed path,
/// on which IDA's Newton failed at small x0 (a blocked port's own flows, not port A's).
/// Those closed forms (3.125-3.127) are the turbulent limit; with the laminar part of
/// (3.99) the simulated blocked-port pressures and leakage differ slightly (e.g. PA(x0)/PS
/// = 0.8178 instead of 0.82 for table 4.6): see tests/components/servo_valve_test.cpp.
class ServoValve final : public core::Component<ServoValve> {
 public:
  static constexpr core::HydraulicPort kP{0, "P", "supply"};
  static constexpr core::HydraulicPort kT{1, "T", "tank (return)"};
  static constexpr core::HydraulicPort kA{2, "A", "actuator port A (opened from P for x > 0)"};
  static constexpr core::HydraulicPort kB{3, "B", "actuator port B (opened from P for x < 0)"};
  static constexpr core::SignalIn kU{4, "u", "normalised input current I/I_rated"};
  static constexpr core::SignalOut kX{5, "x", "spool position (normalised)"};
  static constexpr core::Var kSpool{0, "x_spool", "1", "spool position", 0.1};
  static constexpr core::Var kSpoolVelocity{1, "v_spool", "1/s", "spool velocity", 10.0};
  static constexpr core::ModeId kOpenA{0, "open_A", "1 while x > 0 (P -> A, B -> T on the x >= 0 branch of 3.119)"};

  static inline const core::RealParam kW =
      core::Real("w", "m^2", "area gradient: area per unit normalised spool position").Positive().Optional();
  static inline const core::RealParam kQRated =
      core::Real("Q_rated", "m^3/s", "rated flow, ports A-B short-circuited (4.3)").Positive().Optional();
  static inline const core::RealParam kIRated = core::Real("I_rated", "A", "rated current (table 4.5)").Positive().Optional();
  static inline const core::RealParam kILin =
      core::Real("I_lin", "A", "linearised rated current I*_rated (4.2)").Positive().Optional();
  static inline const core::RealParam kDpRated =
      core::Real("dp_rated", "Pa", "valve pressure drop at which Q_rated is measured").Default(70e5).Positive();
  static inline const core::RealParam kX0 =
      core::Real("x0", "1", "minimum spool opening (leakage)").Positive().Optional();
  static inline const core::RealParam kQS0 =
      core::Real("QS0", "m^3/s", "null (x = 0) leakage flow with blocked ports (4.8)").Positive().Optional();
  static inline const core::RealParam kDpQS0 =
      core::Real("dp_QS0", "Pa", "supply-return pressure at which QS0 is given").Positive().Optional();
  static inline const core::RealParam kK = core::Real("k", "1", "leakage coefficient of (3.119)").NonNegative().Optional();
  // k = sqrt(r/(1-r))/2 - 1 is positive only for r > 0.8 (4.12).
  static inline const core::RealParam kPAx0 =
      core::Real("PA_x0", "1", "blocked-port pressure ratio at x = x0 (4.11)").Above(0.8).Below(1.0).Optional();
  static inline const core::RealParam kCd =
      core::Real("Cd", "1", "discharge coefficient (table 4.6)").Default(0.63).Positive().AtMost(1.0);
  static inline const core::RealParam kDelta =
      core::Real("delta", "1", "laminar flow coefficient (table 4.6)").Default(0.10).Positive();
  static inline const core::RealParam kW0 = core::Real("w0", "rad/s", "spool natural frequency").Positive();
  static inline const core::RealParam kZeta = core::Real("zeta", "1", "spool damping ratio").NonNegative();
  static inline const core::RealParam kU0 = core::Real("u0", "1", "input offset (mechanical + electrical)").Default(0.0);
  static inline const core::RealParam kXSmooth =
      core::Real("x_smooth", "1", "half width of a C1 blend of the area branches at x = 0 (0: exact, an event)")
          .Default(0.0)
          .NonNegative();
  static inline const core::RealParam kVBlocked =
      core::Real("V_blocked", "m^3", "dead volume of an actuator port left unconnected (blocked by a plug)")
          .Default(1e-6)
          .NonNegative();

  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ServoValve",
      .doc = "4-way critical-centre servo valve (3.119/3.120 with leakage, erratum 1), each path the "
             "laminar-turbulent orifice (3.99); port flows (3.114); spool x'' = -w0^2 x - 2 zeta w0 x' + "
             "w0^2 (u + u0) (3.129, 3.167b), output x = spool position. Give w or the rating "
             "(Q_rated, I_rated, I_lin, dp_rated; 4.2-4.7), x0 or (QS0, dp_QS0) (4.8), k or PA_x0 (4.11).",
      .ports = {kP, kT, kA, kB, kU, kX},
      .params = {kW, kQRated, kIRated, kILin, kDpRated, kX0, kQS0, kDpQS0, kK, kPAx0, kCd, kDelta, kW0, kZeta, kU0,
                 kXSmooth, kVBlocked},
      .vars = {kSpool, kSpoolVelocity},
      .uses_fluid = true,
      .modes = {kOpenA},
      .alternatives = {core::OneOf({{"w"}, {"Q_rated", "I_rated", "I_lin"}}), core::OneOf({{"x0"}, {"QS0", "dp_QS0"}}),
                       core::OneOf({{"k"}, {"PA_x0"}})}};

  explicit ServoValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& xs = x.var(kSpool);
    const T& vs = x.var(kSpoolVelocity);
    SpoolAreas<T> a;
    if (x_smooth_ > 0.0) {
      a = ServoSpoolAreas(xs, w_, x0_, k_, x_smooth_);
    } else {
      const bool open_a = x.Switch(kOpenA, xs);
      a = {ServoSupplyAreaBranch(xs, w_, x0_, k_, open_a), ServoSupplyAreaBranch(T(-xs), w_, x0_, k_, !open_a)};
    }
    if (x.guards_only()) return;
    const T q_sa = Flow(x.p(kP) - x.p(kA), a.sa);
    const T q_at = Flow(x.p(kA) - x.p(kT), a.at);
    const T q_pb = Flow(x.p(kP) - x.p(kB), a.at);
    const T q_bt = Flow(x.p(kB) - x.p(kT), a.sa);
    eq.flow(kP) = q_sa + q_pb;
    eq.flow(kT) = -(q_at + q_bt);
    eq.flow(kA) = q_at - q_sa;
    eq.flow(kB) = q_bt - q_pb;
    // A plugged port is a small cavity: without it its pressure is algebraic, balanced
    // between a wide and a nearly closed orifice, and IDA's Newton fails on it.
    if (!Connected(kA)) eq.flow(kA) += BlockedCapacitance(x.p(kA)) * x.p_dot(kA);
    if (!Connected(kB)) eq.flow(kB) += BlockedCapacitance(x.p(kB)) * x.p_dot(kB);
    eq.output(kX) = x.out(kX) - xs;
    // Scaled by 1/w0 and 1/w0^2: entries times the nominals (0.1, 10 1/s) of order 0.1-1.
    eq.internal(kSpool) = (x.var_dot(kSpool) - vs) / w0_;
    eq.internal(kSpoolVelocity) =
        (x.var_dot(kSpoolVelocity) + 2.0 * zeta_ * w0_ * vs) / (w0_ * w0_) + xs - (x.in(kU) + u0_);
  }
  void DeclarePattern(core::Pattern& p) const override;
  bool UsesModes() const override { return x_smooth_ == 0.0; }
  double OutputNominal(int) const override { return kSpool.nominal; }

  double w() const { return w_; }
  double x0() const { return x0_; }
  double k() const { return k_; }
  double A0() const { return w_ * x0_; }  // minimum (leakage) area (4.15)
  double x_smooth() const { return x_smooth_; }

 private:
  template <typename T>
  T Flow(const T& dp, const T& area) const {
    return OrificeFlow(dp, area, rho_, mu_, Cd_, delta_);
  }
  template <typename T>
  T BlockedCapacitance(const T& p) const {
    return V_blocked_ / fluid_->EffectiveBulkModulus(p);
  }

  double Cd_, delta_, rho_, mu_;
  double w_, x0_, k_;
  double w0_, zeta_, u0_, x_smooth_;
  double V_blocked_;
  std::shared_ptr<const core::Fluid> fluid_;
};

}  // namespace hydromech::hydraulic
