#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Check valve (docs/hydraulic-laws.md; Simscape Check Valve (IL) linear parameterisation;
/// check valves 2, 18 of fig. 2.2 and 29 of fig. 2.1): free flow a -> b above
/// the cracking pressure, leakage only in reverse.
///   X = (p_a - p_b - p_crack) / p_range,  A = A_leak + (A_max - A_leak) X_s,
///   q = OrificeFlow(p_a - p_b, A).
/// With f = 0 the opening's clamp is exact and its ends are events (modes `seated`, `full`);
/// the default f = 0.01 is the C1 smoothing and needs none. A_max from exactly one of A_max,
/// d or q_nom (the core checks the alternatives).
class CheckValve final : public core::Component<CheckValve> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet"};
  static constexpr core::ModeId kFull = valve::kFull;
  static constexpr core::ModeId kSeated = valve::kSeated;
  static inline const core::RealParam kPCrack =
      core::Real("p_crack", "Pa", "cracking pressure").Default(0.5e5).NonNegative();
  static inline const core::RealParam kPRange =
      core::Real("p_range", "Pa", "opening range: fully open at p_crack + p_range").Default(1e5).Positive();
  static inline const core::RealParam kAMax = valve::kMaxArea;
  static inline const core::RealParam kD = valve::kDiameter;
  static inline const core::RealParam kQNom =
      core::Real("q_nom", "m^3/s", "flow at the full-open drop p_crack + p_range").Positive().Optional();
  static inline const core::RealParam kALeak = valve::kLeakArea;
  static inline const core::RealParam kCd = valve::kCd;
  static inline const core::RealParam kDelta = valve::kDelta;
  static inline const core::RealParam kF = valve::kSmoothing;
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.CheckValve",
      .doc = "Check valve (docs/hydraulic-laws.md; Simscape Check Valve (IL)): X = (p_a - p_b - p_crack)/p_range, "
             "A = A_leak + (A_max - A_leak) X_s (C1 smoothing 3.2a), q = OrificeFlow(p_a - p_b, A) (3.99); "
             "free flow a -> b, only leakage b -> a. A_max from A_max, d or q_nom at p_crack + p_range.",
      .ports = {kA, kB},
      .params = {kPCrack, kPRange, kAMax, kD, kQNom, kALeak, kCd, kDelta, kF},
      .uses_fluid = true,
      .modes = {kFull, kSeated},
      .alternatives = {valve::kMaxAreaChoice}};

  explicit CheckValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T q = valve_.Flow(x, x.p(kA), x.p(kB), T(p_crack_));
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  const PressureOpenedOrifice& law() const { return valve_; }
  bool UsesModes() const override { return valve_.f == 0.0; }

 private:
  double p_crack_;
  PressureOpenedOrifice valve_;
};

}  // namespace hydromech::hydraulic
