#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Pressure-compensated 2-way flow control valve (docs/hydraulic-laws.md;
/// structure of Wolfram/Modelica TwoWayFlowControlValve; valve 8 of the thesis's
/// fig. 2.2): a metering orifice a -> M in series with a normally open
/// compensator M -> b that closes as the metering drop grows.
///   dp_o = p_a - p_M,   X_c = (dp_o - dp_set) / dp_range
///   A_c  = A_leak + (A_c,max - A_leak) (1 - X_c,s)          (X_c,s: X_c clamped to [0, 1], f > 0: C1 smoothing 3.2a)
///   q    = OrificeFlow(dp_o, A_o) = OrificeFlow(p_M - p_b, A_c)
/// The internal unknown is the metering drop dp_m = p_a - p_M itself, not p_M: the
/// compensator area is steep in it, and p_M near the supply pressure would carry the
/// rounding of p_a into A_c. Its equation compares the metering drop with the drop the
/// compensator's flow needs through the metering orifice, not the two flows:
///   dp_m = OrificeDrop(q, A_o),   q = OrificeFlow(p_a - dp_m - p_b, A_c)
/// (the same solutions: OrificeDrop inverts OrificeFlow). q falls as dp_m rises (the drop left
/// for the compensator shrinks, and it closes), so the residual's slope in dp_m is at least 1
/// everywhere; beyond the laminar zone it is (A_c/A_o)^2 (p_a - p_b - dp_m), at most 9 times
/// the compensator's own drop. A balance of the flows is a difference of square roots whose
/// slope changes by orders of magnitude near zero flow: there IDA's Newton iteration diverged
/// when valve 15 closed behind valve 8 (the plant's hoisting stop, h -> 1e-12 s); a balance of
/// the drops across the compensator grows as 1/A_c^2 as it closes, and diverged in regulation.
/// Both ports carry the metering orifice's flow OrificeFlow(dp_m, A_o) (q at the solution), so
/// the valve conserves the flow at every iterate and its nodes see a flow smooth in dp_m; the
/// compensator's flow, steep in dp_m as it closes, stays inside the valve's own equation (with
/// it on the ports, 1 of 600 random emergency stops failed at the tank node). A metering area
/// from the input is taken at least A_leak (a drop needs an open orifice).
/// Regulated flow above the minimum drop dp_set (1 + (A_o/A_c,max)^2) approx.: the metering
/// drop stays within [dp_set, dp_set + dp_range], so q is between OrificeFlow(dp_set, A_o) and
/// q_set = OrificeFlow(dp_set + dp_range, A_o) (A_o sized from q_set when given). Below it, or
/// in reverse (compensator fully open), an orifice. A_o from q_set or A_o (at most one of the
/// two, the core checks the alternatives), or the input area, which overrides them when connected.
/// With f = 0 the compensator's clamp is exact and its ends are events (modes `closed`:
/// down to its leakage, `open`: fully open; docs/events.md). That is the default: dp_m is
/// an algebraic unknown, and the C1 corner of the smoothed clamp (f > 0) sits in its own
/// equation with a slope that changes by the compensator's gain across 0.5 % of dp_range,
/// where IDA's modified Newton, with the Jacobian of one side, diverges on the other
/// (3 emergency stops in 1000 random variations failed there with f = 0.01).
class FlowControlValve final : public core::Component<FlowControlValve> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet"};
  static constexpr core::SignalIn kArea =
      core::SignalIn{2, "area", "metering area A_o [m^2] (adjustable throttle)"}.Optional();
  static constexpr core::Var kDpM{0, "dp_m", "Pa",
                                  "metering-orifice drop p_a - p_M (p_M between orifice and compensator)", 1e5};
  static constexpr core::ModeId kClosed{0, "closed",
                                        "1 while the compensator is closed to its leakage (f = 0: the exact clamp)"};
  static constexpr core::ModeId kOpen{1, "open", "1 while the compensator is fully open (f = 0: the exact clamp)"};

  static inline const core::RealParam kQSet =
      core::Real("q_set", "m^3/s", "regulated flow (sizes A_o)").Positive().Optional();
  static inline const core::RealParam kAO =
      core::Real("A_o", "m^2", "metering orifice area (alternative to q_set)").Positive().Optional();
  static inline const core::RealParam kDpSet =
      core::Real("dp_set", "Pa", "compensator set drop across the metering orifice").Default(5e5).Positive();
  static inline const core::RealParam kDpRange =
      core::Real("dp_range", "Pa", "compensator regulation range").Default(0.5e5).Positive();
  // Required when neither q_set nor A_o sizes the default: checked in the constructor.
  static inline const core::RealParam kACMax =
      core::Real("A_c_max", "m^2", "fully open compensator area; default 3 A_o").Positive().Optional();
  static inline const core::RealParam kALeak =
      core::Real("A_leak", "m^2", "compensator leakage area; default 1e-6 A_c_max").Positive().Optional();
  static inline const core::RealParam kCd = valve::kCd;
  static inline const core::RealParam kDelta = valve::kDelta;
  static inline const core::RealParam kF = valve::kSmoothing.Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.FlowControlValve",
      .doc = "Pressure-compensated flow control valve (docs/hydraulic-laws.md; valve 8 of fig. 2.2): metering orifice a -> M "
             "(A_o), normally open compensator M -> b with A_c = A_leak + (A_c_max - A_leak)(1 - X_s), "
             "X = (p_a - p_M - dp_set)/dp_range; OrificeFlow(p_a - p_M, A_o) = OrificeFlow(p_M - p_b, A_c) "
             "(3.99) determines the metering drop dp_m = p_a - p_M (internal unknown; solved as "
             "dp_m = OrificeDrop(q, A_o) with q = OrificeFlow(p_M - p_b, A_c)). "
             "Holds q_set = OrificeFlow(dp_set + dp_range, A_o) within sqrt(1 + dp_range/dp_set) above the "
             "minimum drop; an orifice below it and in reverse.",
      .ports = {kA, kB, kArea},
      .params = {kQSet, kAO, kDpSet, kDpRange, kACMax, kALeak, kCd, kDelta, kF},
      .vars = {kDpM},
      .uses_fluid = true,
      .modes = {kClosed, kOpen},
      .alternatives = {core::OneOf({{"q_set"}, {"A_o"}}).Optional()}};

  explicit FlowControlValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    T area = Connected(kArea) ? x.in(kArea) : T(a_o_);
    if (area < a_leak_) area = T(a_leak_);
    const T& dp_o = x.var(kDpM);
    // The compensator's closing X: its area falls from A_c_max (X <= 0) to A_leak (X >= 1).
    const T closing = ValveArea(x, T((dp_o - dp_set_) / dp_range_), 0.0, 1.0, f_, kClosed, kOpen);
    // Held open or regulating past the closed end (f = 0, until the event), the extrapolated
    // area would fall below the leakage: the compensator is closed there.
    T a_c = a_leak_ + (a_c_max_ - a_leak_) * (1.0 - closing);
    if (a_c < a_leak_) a_c = T(a_leak_);
    const T q_c = law_(x.p(kA) - dp_o - x.p(kB), a_c);
    eq.internal(kDpM) = (dp_o - law_.Drop(q_c, area)) / dp_set_;
    const T q = law_(dp_o, area);  // the metering orifice's flow: q_c at the solution, and smooth in dp_m
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }

  bool UsesModes() const override { return f_ == 0.0; }
  double metering_area() const { return a_o_; }
  double regulated_flow() const { return q_scale_; }

 private:
  FlowLaw law_;
  double a_o_, dp_set_, dp_range_, a_c_max_, a_leak_, f_, q_scale_;
};

}  // namespace hydromech::hydraulic
