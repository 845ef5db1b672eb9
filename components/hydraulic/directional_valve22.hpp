#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// 2/2 on/off directional valve (spec valves-accumulator.md 3.7; valves 14-17 of
/// the thesis's fig. 2.2), commanded by a digital signal: energized when
/// cmd > threshold. State: the spool position s in [0, 1] (0 = rest, 1 =
/// energized); the opening is o = s (normally closed) or 1 - s (normally open).
///   command  c = 1 if cmd > threshold else 0
///   "lag":   tau ds/dt = c - s,  tau = t_switch / 3  (95 % of the stroke at t_switch; spec 3.7a)
///   "ramp":  ds/dt = sat((c - s)/eps) / t_switch     (full stroke at constant speed in t_switch,
///            sat a C1 clamp to [-1, 1], final approach with time constant eps t_switch, eps = 0.01)
///   X = (o - x_ov)/(1 - x_ov),  A = A_leak + (A_max - A_leak) X_s,   q = OrificeFlow(p_a - p_b, A)
/// Without a connected cmd input the constant command u is used.
/// Events: mode `energized` switches where cmd crosses the threshold; with f = 0 the
/// opening's clamp to [0, 1] is exact, its ends the modes `seated` and `full`.
class DirectionalValve22 final : public core::Component<DirectionalValve22> {
 public:
  enum { kA, kB, kCmd };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.DirectionalValve22",
      .doc = "2/2 on/off directional valve (spec 3.7, valves 14-17 of fig. 2.2): energized when cmd > threshold; "
             "spool position s (0 rest, 1 energized), opening o = s (normally closed) or 1 - s (normally open); "
             "actuator lag: (t_switch/3) ds/dt = c - s (95 % at t_switch) or ramp: ds/dt = sat((c - s)/0.01)/t_switch; "
             "A = A_leak + (A_max - A_leak) X_s((o - x_ov)/(1 - x_ov)), q = OrificeFlow(p_a - p_b, A) (3.99).",
      .ports = {{"a", core::Domain::kHydraulic, "port a"},
                {"b", core::Domain::kHydraulic, "port b"},
                {"cmd", core::Domain::kSignalIn, "command, energized when > threshold", true}},
      .params = {{"normally", "", "closed or open (the rest position)", core::kRequired, -core::kInf, core::kInf,
                  core::ParamKind::kText, "closed"},
                 OptionalParam("A_max", "m^2", "full-open area"),
                 OptionalParam("d", "m", "full-open diameter (alternative to A_max)"),
                 OptionalParam("q_nom", "m^3/s", "flow at dp_nom through the open valve (alternative to A_max)"),
                 {"dp_nom", "Pa", "pressure drop of q_nom", 5e5, 0.0},
                 OptionalParam("A_leak", "m^2", "leakage area when closed; default 1e-6 A_max"),
                 {"t_switch", "s", "switching time", 0.02, 0.0},
                 {"actuator", "", "lag (first order) or ramp (constant speed)", core::kRequired, -core::kInf,
                  core::kInf, core::ParamKind::kText, "lag"},
                 {"overlap", "1", "spool overlap x_ov: opening starts at s = x_ov", 0.0, 0.0, 0.99},
                 {"threshold", "", "command level that energizes", 0.5},
                 {"u", "", "constant command when cmd is not connected", 0.0},
                 OptionalParam("s0", "1", "start spool position (init given); default: the constant command's"),
                 CdParam(),
                 DeltaParam(),
                 SmoothingParam()},
      .vars = {{"s", "1", "spool position (0 rest, 1 energized)", 1.0}},
      .uses_fluid = true,
      .modes = {ValveOpeningModes()[0], ValveOpeningModes()[1],
                {"energized", "1 while cmd > threshold (the command switches the solenoid: an event)"}}};
  enum { kFull, kSeated, kEnergized };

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
    const T& s = x.var(0);
    if (ramp_) {
      const T z = (c - s) / kRampBand;
      eq.internal(0) = t_switch_ * x.var_dot(0) - (2.0 * SmoothUnitClamp(0.5 * (z + 1.0), 0.01) - 1.0);
    } else {
      eq.internal(0) = t_switch_ / 3.0 * x.var_dot(0) - (c - s);
    }
    const T opening = normally_open_ ? 1.0 - s : s;
    const T q = law_(x.across(kA) - x.across(kB),
                     ValveArea(x, (opening - overlap_) / (1.0 - overlap_), a_leak_, a_max_, f_, kFull, kSeated));
    eq.through(kA) = q;
    eq.through(kB) = -q;
  }
  // No MayDepend override: the command enters as a switch (zero derivative), but the
  // declared pattern must keep it, or the network would think nobody reads it.
  void Start(double* y, double* yp) const override;

  static constexpr double kRampBand = 0.01;
  bool UsesModes() const override { return Connected(kCmd) || f_ == 0.0; }

 private:
  FlowLaw law_;
  double a_max_, a_leak_, t_switch_, overlap_, threshold_, u_, s0_, f_;
  bool normally_open_, ramp_;
};

}  // namespace hydromech::hydraulic
