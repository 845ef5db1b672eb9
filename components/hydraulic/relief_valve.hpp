#pragma once
#include <string>

#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Direct-acting pressure relief valve, static (docs/hydraulic-laws.md;
/// Simscape IL linear parameterisation; valve 9 of the thesis's fig. 2.2, and
/// with the cracking pressure from the signal input the electrically set
/// prime-application valve 10):
///   p_ctrl = p_a - p_b (control "differential") or p_a (control "gauge")
///   X      = (p_ctrl - p_crack) / p_range,          p_full = p_crack + p_range
///   A      = A_leak + (A_max - A_leak) X_s           (X_s: C1 smoothing 3.2a, factor f)
///   q      = OrificeFlow(p_a - p_b, A)               (3.99, from a to b)
/// The leakage area keeps dq/dp > 0 when closed. A_max from exactly one of A_max, d, or
/// q_nom at the full-open pressure; p_range from at most one of p_range, p_full, a
/// pressure-flow gradient (p_range = q_nom / gradient), or else 5 % of p_crack (the core
/// checks the alternatives). The cracking pressure is the input p_set when connected,
/// else p_crack; p_crack may be given beside the input to size p_full and q_nom.
/// With f = 0 the opening's clamp is exact and its ends are events (modes `seated`, `full`);
/// the default f = 0.01 is the C1 smoothing and needs none.
class ReliefValve final : public core::Component<ReliefValve> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet (the relieved side)"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet (tank side)"};
  static constexpr core::SignalIn kSet =
      core::SignalIn{2, "p_set", "cracking pressure [Pa], overrides p_crack"}.Optional();
  static constexpr core::ModeId kFull = valve::kFull;
  static constexpr core::ModeId kSeated = valve::kSeated;

  // p_crack or the input p_set, or both (checked once the connections are known).
  static inline const core::RealParam kPCrack =
      core::Real("p_crack", "Pa", "cracking pressure (unless p_set is connected)").Optional();
  static inline const core::RealParam kPRange =
      core::Real("p_range", "Pa", "regulation range: fully open at p_crack + p_range").Positive().Optional();
  static inline const core::RealParam kPFull =
      core::Real("p_full", "Pa", "full-open pressure (alternative to p_range)").Optional();
  static inline const core::RealParam kGradient =
      core::Real("gradient", "m^3/s/Pa", "pressure-flow gradient q_nom/p_range (with q_nom)").Positive().Optional();
  static inline const core::RealParam kAMax = valve::kMaxArea;
  static inline const core::RealParam kD = valve::kDiameter;
  static inline const core::RealParam kQNom =
      core::Real("q_nom", "m^3/s", "flow at the full-open pressure (alternative to A_max)").Positive().Optional();
  static inline const core::RealParam kALeak = valve::kLeakArea;
  static inline const core::RealParam kCd = valve::kCd;
  static inline const core::RealParam kDelta = valve::kDelta;
  static inline const core::RealParam kF = valve::kSmoothing;
  static inline const core::TextParam kControl = core::Text("control", "differential (p_a - p_b) or gauge (p_a)")
                                                     .Default("differential")
                                                     .OneOf({"differential", "gauge"});
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ReliefValve",
      .doc = "Direct-acting relief valve, static (docs/hydraulic-laws.md; Simscape IL linear parameterisation): "
             "X = (p_ctrl - p_crack)/p_range with p_ctrl = p_a - p_b (or p_a, control gauge), "
             "A = A_leak + (A_max - A_leak) X_s (C1 smoothing 3.2a), q = OrificeFlow(p_a - p_b, A) (3.99). "
             "p_crack from the optional signal input p_set (the electrically set prime-application valve 10 "
             "of fig. 2.2) or the parameter; p_range from p_range, p_full - p_crack, q_nom/gradient or "
             "0.05 p_crack; A_max from A_max, d or q_nom at the full-open pressure.",
      .ports = {kA, kB, kSet},
      .params = {kPCrack, kPRange, kPFull, kGradient, kAMax, kD, kQNom, kALeak, kCd, kDelta, kF, kControl},
      .uses_fluid = true,
      .modes = {kFull, kSeated},
      .alternatives = {core::OneOf({{"p_range"}, {"p_full"}, {"gradient"}}).Optional(), valve::kMaxAreaChoice}};

  explicit ReliefValve(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T p_crack = Connected(kSet) ? x.in(kSet) : T(p_crack_);
    const T q = valve_.Flow(x, x.p(kA), x.p(kB), p_crack);
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  /// Fails (InputError naming p_crack) when neither p_crack nor the input p_set gives the
  /// cracking pressure.
  void CheckConnections() const override;

  const PressureOpenedOrifice& law() const { return valve_; }
  bool UsesModes() const override { return valve_.f == 0.0; }
  double p_crack() const { return p_crack_; }

 private:
  double p_crack_;  // NaN when the input must supply it
  PressureOpenedOrifice valve_;
};

}  // namespace hydromech::hydraulic
