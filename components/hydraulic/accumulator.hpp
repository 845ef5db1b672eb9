#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Gas-charged (bladder/piston) accumulator (docs/hydraulic-laws.md;
/// the structure of Simscape "Gas-Charged Accumulator (IL)"; accumulator 6 of the
/// thesis's fig. 2.2, 21 of fig. 2.1). State: the liquid volume V_L.
///   V_G  = max(V_T - P+(V_L), V_dead/2)                  gas volume (P+ = SmoothPositive, width dV)
///   p_G  = (p_pr + p_atm) (V_T / V_G)^n - p_atm          polytropic gas, absolute inside
///   p_HS = -P(-V_L; K_s, dV) + P(V_L - V_C; K_s, dV)     C1 one-sided hard stops (StopPenalty),
///                                                        V_C = V_T - V_dead
///   p_L  = p_G + p_HS,   q_a = dV_L/dt
///   port: p_a = p_L (capacitive port, no inlet resistance) or, with G_in,
///         dV_L/dt = G_in (p_a - p_L).
/// Below the pre-charge the separator sits on the empty stop: V_L <= 0, the
/// accumulator holds no fluid and only the stop compliance 1/K_s remains.
/// With stop_width = 0 the stops are exact, p_HS = K_s min(V_L, 0) + K_s max(V_L - V_C, 0)
/// and P+(V_L) = max(V_L, 0), as events (modes `empty`, `full`).
/// Optional thermal time constant tau_th (Pourmovahed & Otis 1990):
/// theta = T_g/T_w, dtheta/dt = -(n - 1) theta (dV_G/dt)/V_G + (1 - theta)/tau_th,
/// p_G + p_atm = (p_pr + p_atm)(V_T/V_G) theta; n is then the ratio of specific
/// heats (adiabatic for tau_th -> inf, isothermal for tau_th -> 0). Written with
/// the second state phi = theta (V_G/V_T)^(n-1) (constant along an adiabat), the
/// energy equation needs no dV_G/dt:  theta dphi/dt = phi (1 - theta)/tau_th,
/// p_G + p_atm = (p_pr + p_atm) phi (V_T/V_G)^n.
class Accumulator final : public core::Component<Accumulator> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "liquid port (q > 0 charges)"};
  static constexpr core::Var kV{0, "V", "m^3", "liquid volume V_L", 1e-3};
  /// The second state with tau_th (added at construction, AddVariable).
  static constexpr core::Var kPhi{1, "phi", "1", "adiabat variable theta (V_G/V_T)^(n-1), theta = T_gas/T_wall", 1.0};
  static constexpr core::ModeId kEmpty{0, "empty",
                                       "1 while the separator sits on the empty stop, V_L < 0 (stop_width = 0)"};
  static constexpr core::ModeId kFull{1, "full", "1 while the gas is compressed to V_dead, V_L > V_C (stop_width = 0)"};

  static inline const core::RealParam kV0 =
      core::Real("V0", "m^3", "total volume V_T (gas volume at pre-charge)").Positive();
  static inline const core::RealParam kPPre =
      core::Real("p_pre", "Pa", "gas pre-charge pressure p_pr (gauge)").NonNegative();
  static inline const core::RealParam kN =
      core::Real("n", "1",
                 "polytropic index (1.4 adiabatic N2, 1.0 isothermal); with tau_th the ratio of specific heats")
          .Default(1.4)
          .AtLeast(1.0)
          .AtMost(2.0);
  // Below V0: checked in the constructor.
  static inline const core::RealParam kVDead =
      core::Real("V_dead", "m^3", "minimum gas volume (separator fully compressed); default 0.05 V0")
          .Positive()
          .Optional();
  static inline const core::RealParam kKs =
      core::Real("K_s", "Pa/m^3",
                 "hard-stop stiffness; default 1e3 (p_full + p_atm)/V_C (penetration <= 1e-3 V_C at the full pressure)")
          .Positive()
          .Optional();
  static inline const core::RealParam kStopWidth =
      core::Real("stop_width", "1", "stop smoothing width dV relative to V_C; 0: exact stops as events")
          .Default(1e-4)
          .NonNegative()
          .AtMost(0.1);
  static inline const core::RealParam kGIn =
      core::Real("G_in", "m^3/s/Pa", "inlet (neck) conductance; unset: no inlet resistance").Positive().Optional();
  static inline const core::RealParam kTauTh =
      core::Real("tau_th", "s", "gas heat-transfer time constant; unset: polytropic law").Positive().Optional();
  static inline const core::RealParam kPAtm =
      core::Real("p_atm", "Pa", "atmospheric pressure (the gas law is absolute)").Default(101325.0).NonNegative();
  static inline const core::RealParam kP0 =
      core::Real("p0", "Pa", "start pressure (init given): V_L from the charging curve").Optional();

  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Accumulator",
      .doc = "Gas-charged accumulator (docs/hydraulic-laws.md; Simscape Gas-Charged Accumulator (IL)): "
             "state V_L; p_G = (p_pr + p_atm)(V_T/V_G)^n - p_atm with V_G = V_T - P+(V_L); C1 hard stops "
             "p_HS = -P(-V_L; K_s, dV) + P(V_L - V_C; K_s, dV), V_C = V_T - V_dead; p_a = p_G + p_HS "
             "(or dV_L/dt = G_in (p_a - p_L) with G_in); q_a = dV_L/dt. Below the pre-charge it holds no fluid "
             "(V_L <= 0 on the empty stop). Optional gas heat transfer tau_th: theta = T_g/T_w, "
             "dtheta/dt = -(n-1) theta dV_G/dt / V_G + (1-theta)/tau_th, p_G + p_atm = (p_pr + p_atm)(V_T/V_G) theta, "
             "solved with the extra state phi = theta (V_G/V_T)^(n-1): theta dphi/dt = phi (1 - theta)/tau_th.",
      .ports = {kA},
      .params = {kV0, kPPre, kN, kVDead, kKs, kStopWidth, kGIn, kTauTh, kPAtm, kP0},
      .vars = {kV},
      .modes = {kEmpty, kFull}};

  explicit Accumulator(const core::Parameters& p);

  /// Gas volume at the liquid volume's positive part.
  template <typename T>
  T GasVolume(const T& v_plus) const {
    return Max(T(v_t_) - v_plus, T(0.5 * v_dead_));
  }
  /// Liquid-side pressure p_L for the liquid volume and the adiabat variable phi (1 without tau_th),
  /// the C1 stops (no held modes needed).
  template <typename T>
  T LiquidPressure(const T& v_l, const T& phi) const {
    const T stops = StopPenalty(v_l - v_c_, k_s_, dv_) - StopPenalty(-v_l, k_s_, dv_);
    return GasPressure(SmoothPositive(v_l, dv_), phi) + stops;
  }
  /// The same with the stops as events when stop_width = 0.
  template <typename T>
  T LiquidPressure(const core::Locals<T>& x, const T& v_l, const T& phi, T* v_plus) const {
    *v_plus = PositivePart(x, v_l, dv_, kEmpty);
    const T stops = StopForce(x, T(v_l - v_c_), k_s_, dv_, kFull) - StopForce(x, T(-v_l), k_s_, dv_, kEmpty);
    return GasPressure(*v_plus, phi) + stops;
  }
  template <typename T>
  T GasPressure(const T& v_plus, const T& phi) const {
    return p_pre_abs_ * phi * pow(v_t_ / GasVolume(v_plus), n_) - p_atm_;
  }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& v_l = x.var(kV);
    const T phi = thermal_ ? x.var(phi_) : T(1.0);
    T v_plus;
    const T p_l = LiquidPressure(x, v_l, phi, &v_plus);
    if (g_in_ > 0.0) {
      // The neck flow is the port's flow: the node sees the conductance G_in.
      const T q = g_in_ * (x.p(kA) - p_l);
      eq.flow(kA) = q;
      eq.internal(kV) = (x.var_dot(kV) - q) / (g_in_ * 1e5);
    } else {
      eq.flow(kA) = x.var_dot(kV);
      eq.internal(kV) = (x.p(kA) - p_l) / 1e5;
    }
    if (thermal_) {
      const T theta = phi * pow(v_t_ / GasVolume(v_plus), n_ - 1.0);  // T_g / T_w
      eq.internal(phi_) = theta * x.var_dot(phi_) - phi * (1.0 - theta) / tau_th_;
    }
  }

  void Start(core::StartValues& s) const override;
  bool UsesModes() const override { return dv_ == 0.0; }

  /// Charging curve inverted: V_L with p_L(V_L, phi) = p, by bisection (p_L increases with V_L).
  double VolumeAt(double p, double phi = 1.0) const;
  double liquid_capacity() const { return v_c_; }
  double stop_stiffness() const { return k_s_; }

 private:
  double v_t_, p_pre_, p_pre_abs_, n_, v_dead_, v_c_, k_s_, dv_, g_in_, tau_th_, p_atm_, p0_;
  bool thermal_;
  core::VarId phi_{-1};  // kPhi, with tau_th only
};

}  // namespace hydromech::hydraulic
