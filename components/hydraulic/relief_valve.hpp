#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Direct-acting pressure relief valve, static (spec valves-accumulator.md 3.3,
/// Simscape IL linear parameterisation; valve 9 of the thesis's fig. 2.2, and
/// with the cracking pressure from the signal input the electrically set
/// prime-application valve 10):
///   p_ctrl = p_a - p_b (control "differential") or p_a (control "gauge")
///   X      = (p_ctrl - p_crack) / p_range,          p_full = p_crack + p_range
///   A      = A_leak + (A_max - A_leak) X_s           (X_s: C1 smoothing 3.2a, factor f)
///   q      = OrificeFlow(p_a - p_b, A)               (3.99, from a to b)
/// The leakage area keeps dq/dp > 0 when closed. A_max from A_max, d, or q_nom
/// at the full-open pressure; p_range from p_range, p_full, a pressure-flow
/// gradient (p_range = q_nom / gradient) or 5 % of p_crack.
/// With f = 0 the opening's clamp is exact and its ends are events (modes `seated`, `full`);
/// the default f = 0.01 is the C1 smoothing and needs none.
class ReliefValve final : public core::Component<ReliefValve> {
 public:
  enum { kA, kB, kSet };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ReliefValve",
      .doc = "Direct-acting relief valve, static (spec 3.3, Simscape IL linear parameterisation): "
             "X = (p_ctrl - p_crack)/p_range with p_ctrl = p_a - p_b (or p_a, control gauge), "
             "A = A_leak + (A_max - A_leak) X_s (C1 smoothing 3.2a), q = OrificeFlow(p_a - p_b, A) (3.99). "
             "p_crack from the optional signal input p_set (the electrically set prime-application valve 10 "
             "of fig. 2.2) or the parameter; p_range from p_range, p_full - p_crack, q_nom/gradient or "
             "0.05 p_crack; A_max from A_max, d or q_nom at the full-open pressure.",
      .ports = {{"a", core::Domain::kHydraulic, "inlet (the relieved side)"},
                {"b", core::Domain::kHydraulic, "outlet (tank side)"},
                {"p_set", core::Domain::kSignalIn, "cracking pressure [Pa], overrides p_crack", true}},
      .params = {OptionalParam("p_crack", "Pa", "cracking pressure (unless p_set is connected)"),
                 OptionalParam("p_range", "Pa", "regulation range: fully open at p_crack + p_range"),
                 OptionalParam("p_full", "Pa", "full-open pressure (alternative to p_range)"),
                 OptionalParam("gradient", "m^3/s/Pa", "pressure-flow gradient q_nom/p_range (with q_nom)"),
                 OptionalParam("A_max", "m^2", "full-open area"),
                 OptionalParam("d", "m", "full-open diameter (alternative to A_max)"),
                 OptionalParam("q_nom", "m^3/s", "flow at the full-open pressure (alternative to A_max)"),
                 OptionalParam("A_leak", "m^2", "leakage area when closed; default 1e-6 A_max"),
                 CdParam(),
                 DeltaParam(),
                 SmoothingParam(),
                 {"control", "", "differential (p_a - p_b) or gauge (p_a)", core::kRequired, -core::kInf,
                  core::kInf, core::ParamKind::kText, "differential"}},
      .uses_fluid = true,
      .modes = ValveOpeningModes()};

  explicit ReliefValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T p_crack = Connected(kSet) ? x.in(kSet) : T(p_crack_);
    const T q = valve_.Flow(x, x.across(kA), x.across(kB), p_crack);
    eq.through(kA) = q;
    eq.through(kB) = -q;
  }
  void Start(double* y, double* yp) const override;

  const PressureOpenedOrifice& law() const { return valve_; }
  bool UsesModes() const override { return valve_.f == 0.0; }
  double p_crack() const { return p_crack_; }

 private:
  double p_crack_;  // NaN when the input must supply it
  PressureOpenedOrifice valve_;
  std::string name_;
};

}  // namespace hydromech::hydraulic
