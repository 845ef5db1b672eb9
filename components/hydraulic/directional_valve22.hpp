#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// 2/2 on/off directional valve (docs/hydraulic-laws.md; valves 14-17 of
/// the thesis's fig. 2.2), commanded by a digital signal: energized when
/// cmd > threshold. State: the spool position s in [0, 1] (0 = rest, 1 =
/// energized); the opening is o = s (normally closed) or 1 - s (normally open).
///   command  c = 1 if cmd > threshold else 0
///   "lag":   tau ds/dt = c - s,  tau = t_switch / 3  (95 % of the stroke at t_switch)
///   "ramp":  ds/dt = sat((c - s)/eps) / t_switch     (full stroke at constant speed in t_switch,
///            sat a C1 clamp to [-1, 1], final approach with time constant eps t_switch, eps = 0.01)
///   X = (o - x_ov)/(1 - x_ov),  A = A_leak + (A_max - A_leak) X_s,   q = OrificeFlow(p_a - p_b, A)
/// Without a connected cmd input the constant command u is used.
/// Events: mode `energized` switches where cmd crosses the threshold; with f = 0 the
/// opening's clamp to [0, 1] is exact, its ends the modes `seated` and `full`.
/// A_max from exactly one of A_max, d or q_nom (the core checks the alternatives).
class DirectionalValve22 final : public core::Component<DirectionalValve22> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "port a"};
  static constexpr core::HydraulicPort kB{1, "b", "port b"};
  static constexpr core::SignalIn kCmd = core::SignalIn{2, "cmd", "command, energized when > threshold"}.Optional();
  static constexpr core::Var kS{0, "s", "1", "spool position (0 rest, 1 energized)", 1.0};
  static constexpr core::ModeId kFull = valve::kFull;
  static constexpr core::ModeId kSeated = valve::kSeated;
  static constexpr core::ModeId kEnergized{2, "energized",
                                           "1 while cmd > threshold (the command switches the solenoid: an event)"};

  static inline const core::TextParam kNormally =
      core::Text("normally", "closed or open (the rest position)").Default("closed").OneOf({"closed", "open"});
  static inline const core::RealParam kAMax = valve::kMaxArea;
  static inline const core::RealParam kD = valve::kDiameter;
  static inline const core::RealParam kQNom =
      core::Real("q_nom", "m^3/s", "flow at dp_nom through the open valve (alternative to A_max)")
          .Positive()
          .Optional();
  static inline const core::RealParam kDpNom =
      core::Real("dp_nom", "Pa", "pressure drop of q_nom").Default(5e5).Positive();
  static inline const core::RealParam kALeak = valve::kLeakArea;
  static inline const core::RealParam kTSwitch = core::Real("t_switch", "s", "switching time").Default(0.02).Positive();
  static inline const core::TextParam kActuator =
      core::Text("actuator", "lag (first order) or ramp (constant speed)").Default("lag").OneOf({"lag", "ramp"});
  static inline const core::RealParam kOverlap =
      core::Real("overlap", "1", "spool overlap x_ov: opening starts at s = x_ov")
          .Default(0.0)
          .NonNegative()
          .AtMost(0.99);
  static inline const core::RealParam kThreshold =
      core::Real("threshold", "", "command level that energizes").Default(0.5);
  static inline const core::RealParam kU =
      core::Real("u", "", "constant command when cmd is not connected").Default(0.0);
  static inline const core::RealParam kS0 =
      core::Real("s0", "1", "start spool position (init given); default: the constant command's").Optional();
  static inline const core::RealParam kCd = valve::kCd;
  static inline const core::RealParam kDelta = valve::kDelta;
  static inline const core::RealParam kF = valve::kSmoothing;
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.DirectionalValve22",
      .doc = "2/2 on/off directional valve (docs/hydraulic-laws.md; valves 14-17 of fig. 2.2): energized when cmd > threshold; "
             "spool position s (0 rest, 1 energized), opening o = s (normally closed) or 1 - s (normally open); "
             "actuator lag: (t_switch/3) ds/dt = c - s (95 % at t_switch) or ramp: ds/dt = sat((c - s)/0.01)/t_switch; "
             "A = A_leak + (A_max - A_leak) X_s((o - x_ov)/(1 - x_ov)), q = OrificeFlow(p_a - p_b, A) (3.99).",
      .ports = {kA, kB, kCmd},
      .params = {kNormally, kAMax, kD, kQNom, kDpNom, kALeak, kTSwitch, kActuator, kOverlap, kThreshold, kU, kS0, kCd,
                 kDelta, kF},
      .vars = {kS},
      .uses_fluid = true,
      .modes = {kFull, kSeated, kEnergized},
      .alternatives = {valve::kMaxAreaChoice}};

  explicit DirectionalValve22(const core::Parameters& p);

  template <typename T>
  T Area(const T& s) const {
    const T opening = normally_open_ ? 1.0 - s : s;
    return ValveArea((opening - overlap_) / (1.0 - overlap_), a_leak_, a_max_, f_);
  }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T u = Connected(kCmd) ? T(Value(x.in(kCmd))) : T(u_);  // a switch: no derivative
    const double c = x.Switch(kEnergized, u - threshold_) ? 1.0 : 0.0;
    const T& s = x.var(kS);
    if (ramp_) {
      const T z = (c - s) / kRampBand;
      eq.internal(kS) = t_switch_ * x.var_dot(kS) - (2.0 * SmoothUnitClamp(0.5 * (z + 1.0), 0.01) - 1.0);
    } else {
      eq.internal(kS) = t_switch_ / 3.0 * x.var_dot(kS) - (c - s);
    }
    const T opening = normally_open_ ? 1.0 - s : s;
    const T q = law_(x.p(kA) - x.p(kB),
                     ValveArea(x, (opening - overlap_) / (1.0 - overlap_), a_leak_, a_max_, f_, kFull, kSeated));
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  // No DeclarePattern: the command enters as a switch (zero derivative), but the
  // declared pattern must keep it, or the network would think nobody reads it.
  void Start(core::StartValues& s) const override;

  static constexpr double kRampBand = 0.01;
  bool UsesModes() const override { return Connected(kCmd) || f_ == 0.0; }

 private:
  FlowLaw law_;
  double a_max_, a_leak_, t_switch_, overlap_, threshold_, u_, s0_, f_;
  bool normally_open_, ramp_;
};

}  // namespace hydromech::hydraulic
