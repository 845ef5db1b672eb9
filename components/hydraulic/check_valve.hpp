#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Check valve (spec 3.5, Simscape Check Valve (IL) linear parameterisation;
/// check valves 2, 18 of fig. 2.2 and 29 of fig. 2.1): free flow a -> b above
/// the cracking pressure, leakage only in reverse.
///   X = (p_a - p_b - p_crack) / p_range,  A = A_leak + (A_max - A_leak) X_s,
///   q = OrificeFlow(p_a - p_b, A).
/// With f = 0 the opening's clamp is exact and its ends are events (modes `seated`, `full`);
/// the default f = 0.01 is the C1 smoothing and needs none.
class CheckValve final : public core::Component<CheckValve> {
 public:
  enum { kA, kB };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.CheckValve",
      .doc = "Check valve (spec 3.5, Simscape Check Valve (IL)): X = (p_a - p_b - p_crack)/p_range, "
             "A = A_leak + (A_max - A_leak) X_s (C1 smoothing 3.2a), q = OrificeFlow(p_a - p_b, A) (3.99); "
             "free flow a -> b, only leakage b -> a. A_max from A_max, d or q_nom at p_crack + p_range.",
      .ports = {{"a", core::Domain::kHydraulic, "inlet"}, {"b", core::Domain::kHydraulic, "outlet"}},
      .params = {{"p_crack", "Pa", "cracking pressure", 0.5e5, 0.0},
                 {"p_range", "Pa", "opening range: fully open at p_crack + p_range", 1e5, 0.0},
                 OptionalParam("A_max", "m^2", "full-open area"),
                 OptionalParam("d", "m", "full-open diameter (alternative to A_max)"),
                 OptionalParam("q_nom", "m^3/s", "flow at the full-open drop p_crack + p_range"),
                 OptionalParam("A_leak", "m^2", "leakage area when closed; default 1e-6 A_max"),
                 CdParam(),
                 DeltaParam(),
                 SmoothingParam()},
      .uses_fluid = true,
      .modes = ValveOpeningModes()};

  explicit CheckValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T q = valve_.Flow(x, x.across(kA), x.across(kB), T(p_crack_));
    eq.through(kA) = q;
    eq.through(kB) = -q;
  }
  const PressureOpenedOrifice& law() const { return valve_; }
  bool UsesModes() const override { return valve_.f == 0.0; }

 private:
  double p_crack_;
  PressureOpenedOrifice valve_;
};

}  // namespace hydromech::hydraulic
