#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Variable-displacement pressure-compensated pump as a flow source (thesis
/// section 2.1: piston pump 4 whose built-in mechanical regulator sets the
/// swash plate, "the pump can thus be seen as a flow source"; drain leakage to
/// tank; the check valve 29 is a separate hydraulic.CheckValve). With the
/// pressure rise dp = p_p - p_t and the displacement fraction eps (swash plate):
///   eps_ss(dp) = 1 - X_s((dp - p_set + p_band) / p_band)   (full flow up to p_set - p_band, none at p_set;
///                                                            X_s the C1 smoothing 3.2a)
///   tau deps/dt = eps_ss(dp) - eps                          (tau = 0: eps = eps_ss, no swash-plate lag)
///   q_out = q_max n eps - G_leak dp,   G_leak = (1 - eta_v) q_max / p_set unless given
/// n is the optional signal input speed (drive speed / nominal speed, 1 when not
/// connected): a stopping motor (an emergency stop) ramps it to 0.
/// Ports: p delivers q_out (through(p) = -q_out), t supplies it (through(t) = q_out).
/// With f = 0 the compensator's clamp is exact and its ends are events (modes `deadhead`:
/// eps_ss = 0 at and above p_set, `full_flow`: eps_ss = 1 below p_set - p_band).
class Pump final : public core::Component<Pump> {
 public:
  static constexpr core::HydraulicPort kP{0, "p", "pressure port (delivers the flow)"};
  static constexpr core::HydraulicPort kT{1, "t", "suction / drain (tank)"};
  static constexpr core::SignalIn kSpeed =
      core::SignalIn{2, "speed", "relative drive speed n (1 = nominal)"}.Optional();
  static constexpr core::Var kEps{0, "eps", "1", "displacement fraction (swash-plate angle / maximum)", 1.0};
  static constexpr core::ModeId kDeadhead{
      0, "deadhead", "1 while the compensator holds no flow (p - p_t >= p_set; f = 0: the exact clamp)"};
  static constexpr core::ModeId kFullFlow{1, "full_flow", "1 while below the regulation band (f = 0: the exact clamp)"};

  static inline const core::RealParam kQMax =
      core::Real("q_max", "m^3/s", "maximum geometric flow (displacement x speed)").Positive();
  static inline const core::RealParam kPSet =
      core::Real("p_set", "Pa", "compensator setting (deadhead pressure rise)").Positive();
  // At most p_set: checked in the constructor.
  static inline const core::RealParam kPBand =
      core::Real("p_band", "Pa", "regulation band: full flow up to p_set - p_band").Default(5e5).Positive();
  static inline const core::RealParam kGLeak =
      core::Real("G_leak", "m^3/s/Pa", "drain leakage conductance; default (1 - eta_v) q_max / p_set")
          .NonNegative()
          .Optional();
  static inline const core::RealParam kEtaV =
      core::Real("eta_v", "1", "volumetric efficiency at p_set (sets the default G_leak)")
          .Default(0.98)
          .NonNegative()
          .AtMost(1.0);
  static inline const core::RealParam kTau =
      core::Real("tau", "s", "swash-plate (compensator) time constant; 0: instantaneous").Default(0.0).NonNegative();
  static inline const core::RealParam kEps0 =
      core::Real("eps0", "1", "start displacement fraction (init given, tau > 0)")
          .Default(1.0)
          .NonNegative()
          .AtMost(1.0);
  static inline const core::RealParam kF = valve::kSmoothing;
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Pump",
      .doc = "Variable-displacement pressure-compensated pump, flow source (thesis 2.1): displacement fraction eps, "
             "tau deps/dt = eps_ss - eps with eps_ss = 1 - X_s((p_p - p_t - p_set + p_band)/p_band) (full flow "
             "below p_set - p_band, deadhead at p_set; tau = 0: algebraic), delivered flow "
             "q = q_max n eps - G_leak (p_p - p_t) (drain leakage, G_leak = (1 - eta_v) q_max/p_set by default; "
             "n = the optional input speed, relative drive speed, 1 when unconnected).",
      .ports = {kP, kT, kSpeed},
      .params = {kQMax, kPSet, kPBand, kGLeak, kEtaV, kTau, kEps0, kF},
      .vars = {kEps},
      .modes = {kDeadhead, kFullFlow}};

  explicit Pump(const core::Parameters& p);

  /// eps_ss: 1 - the compensator's clamp (events with f = 0).
  template <typename T>
  T SteadyFraction(const core::Locals<T>& x, const T& dp) const {
    return 1.0 - ValveArea(x, T((dp - p_set_ + p_band_) / p_band_), 0.0, 1.0, f_, kDeadhead, kFullFlow);
  }
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T dp = x.p(kP) - x.p(kT);
    const T& eps = x.var(kEps);
    eq.internal(kEps) = tau_ * x.var_dot(kEps) - (SteadyFraction(x, dp) - eps);
    const T n = Connected(kSpeed) ? x.in(kSpeed) : T(1.0);
    const T q = q_max_ * n * eps - g_leak_ * dp;
    eq.flow(kP) = -q;
    eq.flow(kT) = q;
  }
  void Start(core::StartValues& s) const override {
    if (tau_ > 0.0) s.var(kEps) = eps0_;
  }
  double leakage_conductance() const { return g_leak_; }
  bool UsesModes() const override { return f_ == 0.0; }

 private:
  double q_max_, p_set_, p_band_, g_leak_, tau_, eps0_, f_;
};

}  // namespace hydromech::hydraulic
