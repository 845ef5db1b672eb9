#pragma once
#include <numbers>
#include <string>

#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Direct-acting relief valve with poppet dynamics (docs/hydraulic-laws.md
/// 3.4, Merritt 1967): states lift x (0 = seated) and velocity v.
///   dx/dt = v
///   m_eq dv/dt = A_s (p_a - p_b) - k (x + x_pre) - b v - K_ff A(x) (p_a - p_b) + F_stop
///   k x_pre = A_s p_crack           (preload; p_crack from the input p_set when connected)
///   m_eq = m + m_spring / 3,  A_s = pi d_s^2 / 4
///   A(x) = A_leak + pi d_s x+                                   (flat seat)
///   A(x) = A_leak + pi x+ sin(alpha) (d_s - x+ sin(alpha) cos(alpha))   (cone, half-angle alpha)
///   F_stop = P(-x; K_c, dx) - P(x - x_max; K_c, dx)   (C1 penalty stops, dx = stop_width x_max)
///   q = OrificeFlow(p_a - p_b, A(x))
/// x+ is SmoothPositive(x, dx). With stop_width = 0 the stops are exact, F_stop = K_c max(-x, 0)
/// - K_c max(x - x_max, 0) and x+ = max(x, 0), as events (modes `seated`, `at_max`).
/// K_ff = 2 Cd Cv cos(theta_jet) is the steady flow force coefficient (0: none). Static
/// equivalent: x_eq = A_s (dp - p_crack)/k, p_range = k x_max / A_s; natural frequency sqrt(k / m_eq).
/// The cracking pressure is the input p_set when connected, else p_crack (one of the two is
/// needed: checked once the connections are known, once the connections are known).
class ReliefValveDynamic final : public core::Component<ReliefValveDynamic> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "inlet (the relieved side)"};
  static constexpr core::HydraulicPort kB{1, "b", "outlet (tank side)"};
  static constexpr core::SignalIn kSet =
      core::SignalIn{2, "p_set", "cracking pressure [Pa] (sets the preload)"}.Optional();
  static constexpr core::Var kX{0, "x", "m", "poppet lift (0 = seated)", 1e-3};
  static constexpr core::Var kV{1, "v", "m/s", "poppet velocity", 0.1};
  static constexpr core::ModeId kSeated{0, "seated", "1 while the poppet presses on its seat (stop_width = 0)"};
  static constexpr core::ModeId kAtMax{1, "at_max", "1 while the poppet presses on its stroke end (stop_width = 0)"};

  static inline const core::RealParam kDs = core::Real("d_s", "m", "seat diameter").Positive();
  // p_crack or the input p_set (both: p_set wins; checked once the connections are known).
  static inline const core::RealParam kPCrack =
      core::Real("p_crack", "Pa", "cracking pressure (unless p_set is connected)").Optional();
  static inline const core::RealParam kK = core::Real("k", "N/m", "spring rate").Positive();
  // m + m_spring/3 > 0: checked in the constructor.
  static inline const core::RealParam kM = core::Real("m", "kg", "poppet mass").NonNegative();
  static inline const core::RealParam kMSpring =
      core::Real("m_spring", "kg", "spring mass (a third of it moves with the poppet)").Default(0.0).NonNegative();
  static inline const core::RealParam kDamping =
      core::Real("b", "N*s/m", "viscous damping; default 2 * 0.5 * sqrt(k m_eq) (damping ratio 0.5)")
          .NonNegative()
          .Optional();
  static inline const core::RealParam kXMax = core::Real("x_max", "m", "stroke").Positive();
  static inline const core::RealParam kKc =
      core::Real("K_c", "N/m", "stop contact stiffness").Default(1e8).NonNegative();
  static inline const core::RealParam kStopWidth =
      core::Real("stop_width", "1", "stop smoothing width relative to x_max; 0: exact stops as events")
          .Default(1e-3)
          .NonNegative()
          .AtMost(0.1);
  static inline const core::RealParam kAlpha = core::Real("alpha", "rad", "cone half-angle; unset: flat seat")
                                                   .Above(0.0)
                                                   .Below(std::numbers::pi / 2.0)
                                                   .Optional();
  static inline const core::RealParam kKff =
      core::Real("K_ff", "1", "flow-force coefficient 2 Cd Cv cos(theta_jet) (0: no flow force)")
          .Default(0.0)
          .NonNegative()
          .AtMost(2.0);
  static inline const core::RealParam kALeak =
      core::Real("A_leak", "m^2", "leakage area; default 1e-6 of the area at x_max").Positive().Optional();
  static inline const core::RealParam kCd = valve::kCd;
  static inline const core::RealParam kDelta = valve::kDelta;
  static inline const core::RealParam kX0 = core::Real("x0", "m", "start lift (init given)").Default(0.0);
  static inline const core::RealParam kV0 = core::Real("v0", "m/s", "start velocity (init given)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ReliefValveDynamic",
      .doc =
          "Relief valve with poppet dynamics (docs/hydraulic-laws.md): dx/dt = v, m_eq dv/dt = A_s (p_a - p_b) - "
          "k (x + x_pre) - b v - K_ff A(x) (p_a - p_b) + F_stop, k x_pre = A_s p_crack (p_crack from the "
          "optional input p_set), m_eq = m + m_spring/3, A(x) = A_leak + pi d_s x+ (flat seat) or "
          "pi x+ sin(alpha)(d_s - x+ sin(alpha) cos(alpha)) (cone), C1 penalty stops at 0 and x_max, "
          "q = OrificeFlow(p_a - p_b, A(x)) (3.99).",
      .ports = {kA, kB, kSet},
      .params = {kDs, kPCrack, kK, kM, kMSpring, kDamping, kXMax, kKc, kStopWidth, kAlpha, kKff, kALeak, kCd, kDelta,
                 kX0, kV0},
      .vars = {kX, kV},
      .uses_fluid = true,
      .modes = {kSeated, kAtMax}};

  explicit ReliefValveDynamic(const core::Parameters& p);

  /// Opening area at the lift's positive part xp.
  template <typename T>
  T Area(const T& xp) const {
    if (!cone_) return a_leak_ + kPi * d_s_ * xp;
    return a_leak_ + kPi * xp * sin_a_ * (d_s_ - xp * sin_a_ * cos_a_);
  }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& lift = x.var(kX);
    const T& v = x.var(kV);
    const T dp = x.p(kA) - x.p(kB);
    const T p_crack = Connected(kSet) ? x.in(kSet) : T(p_crack_);
    const T seat = StopForce(x, T(-lift), k_c_, dx_, kSeated);
    const T lift_plus = PositivePart(x, lift, dx_, kSeated);
    const T area = Area(lift_plus);
    const T force = a_s_ * (dp - p_crack) - k_ * lift - b_ * v - k_ff_ * area * dp + seat -
                    StopForce(x, T(lift - x_max_), k_c_, dx_, kAtMax);
    eq.internal(kX) = (x.var_dot(kX) - v) / kV.nominal;  // scaled by the velocity nominal
    eq.internal(kV) = (m_eq_ * x.var_dot(kV) - force) / f_scale_;
    const T q = law_(dp, area);
    eq.flow(kA) = q;
    eq.flow(kB) = -q;
  }
  /// Fails (InputError naming p_crack) when neither p_crack nor the input p_set gives the
  /// cracking pressure.
  void CheckConnections() const override;
  void Start(core::StartValues& s) const override;
  bool UsesModes() const override { return dx_ == 0.0; }

  double seat_area() const { return a_s_; }
  double equivalent_mass() const { return m_eq_; }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  FlowLaw law_;
  double d_s_, a_s_, p_crack_, k_, m_eq_, b_, x_max_, k_c_, dx_, k_ff_, a_leak_, sin_a_, cos_a_, x0_, v0_, f_scale_;
  bool cone_;
};

}  // namespace hydromech::hydraulic
