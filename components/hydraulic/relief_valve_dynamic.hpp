#pragma once
#include "components/hydraulic/valve_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Direct-acting relief valve with poppet dynamics (spec valves-accumulator.md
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
/// - K_c max(x - x_max, 0) and x+ = max(x, 0), as events (modes `seated`, `at_max`). K_ff = 2 Cd Cv cos(theta_jet) is the steady flow
/// force coefficient (0: none). Static equivalent: x_eq = A_s (dp - p_crack)/k,
/// p_range = k x_max / A_s; natural frequency sqrt(k / m_eq).
class ReliefValveDynamic final : public core::Component<ReliefValveDynamic> {
 public:
  enum { kA, kB, kSet };
  enum { kSeated, kAtMax };  // modes
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ReliefValveDynamic",
      .doc = "Relief valve with poppet dynamics (spec 3.4): dx/dt = v, m_eq dv/dt = A_s (p_a - p_b) - "
             "k (x + x_pre) - b v - K_ff A(x) (p_a - p_b) + F_stop, k x_pre = A_s p_crack (p_crack from the "
             "optional input p_set), m_eq = m + m_spring/3, A(x) = A_leak + pi d_s x+ (flat seat) or "
             "pi x+ sin(alpha)(d_s - x+ sin(alpha) cos(alpha)) (cone), C1 penalty stops at 0 and x_max, "
             "q = OrificeFlow(p_a - p_b, A(x)) (3.99).",
      .ports = {{"a", core::Domain::kHydraulic, "inlet (the relieved side)"},
                {"b", core::Domain::kHydraulic, "outlet (tank side)"},
                {"p_set", core::Domain::kSignalIn, "cracking pressure [Pa] (sets the preload)", true}},
      .params = {{"d_s", "m", "seat diameter", core::kRequired, 0.0},
                 OptionalParam("p_crack", "Pa", "cracking pressure (unless p_set is connected)"),
                 {"k", "N/m", "spring rate", core::kRequired, 0.0},
                 {"m", "kg", "poppet mass", core::kRequired, 0.0},
                 {"m_spring", "kg", "spring mass (a third of it moves with the poppet)", 0.0, 0.0},
                 OptionalParam("b", "N*s/m", "viscous damping; default 2 * 0.5 * sqrt(k m_eq) (damping ratio 0.5)"),
                 {"x_max", "m", "stroke", core::kRequired, 0.0},
                 {"K_c", "N/m", "stop contact stiffness", 1e8, 0.0},
                 {"stop_width", "1", "stop smoothing width relative to x_max; 0: exact stops as events", 1e-3, 0.0,
                  0.1},
                 OptionalParam("alpha", "rad", "cone half-angle; unset: flat seat"),
                 {"K_ff", "1", "flow-force coefficient 2 Cd Cv cos(theta_jet) (0: no flow force)", 0.0, 0.0, 2.0},
                 OptionalParam("A_leak", "m^2", "leakage area; default 1e-6 of the area at x_max"),
                 CdParam(),
                 DeltaParam(),
                 {"x0", "m", "start lift (init given)", 0.0},
                 {"v0", "m/s", "start velocity (init given)", 0.0}},
      .vars = {{"x", "m", "poppet lift (0 = seated)", 1e-3}, {"v", "m/s", "poppet velocity", 0.1}},
      .uses_fluid = true,
      .modes = {{"seated", "1 while the poppet presses on its seat (stop_width = 0)"},
                {"at_max", "1 while the poppet presses on its stroke end (stop_width = 0)"}}};

  explicit ReliefValveDynamic(const core::Parameters& p);

  /// Opening area at the lift's positive part xp.
  template <typename T>
  T Area(const T& xp) const {
    if (!cone_) return a_leak_ + kPi * d_s_ * xp;
    return a_leak_ + kPi * xp * sin_a_ * (d_s_ - xp * sin_a_ * cos_a_);
  }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& lift = x.var(0);
    const T& v = x.var(1);
    const T dp = x.across(kA) - x.across(kB);
    const T p_crack = Connected(kSet) ? x.in(kSet) : T(p_crack_);
    const T seat = StopForce(x, T(-lift), k_c_, dx_, kSeated);
    const T lift_plus = PositivePart(x, lift, dx_, kSeated);
    const T area = Area(lift_plus);
    const T force = a_s_ * (dp - p_crack) - k_ * lift - b_ * v - k_ff_ * area * dp + seat -
                    StopForce(x, T(lift - x_max_), k_c_, dx_, kAtMax);
    eq.internal(0) = (x.var_dot(0) - v) / 0.1;  // scaled by the velocity nominal
    eq.internal(1) = (m_eq_ * x.var_dot(1) - force) / f_scale_;
    const T q = law_(dp, area);
    eq.through(kA) = q;
    eq.through(kB) = -q;
  }
  void Start(double* y, double* yp) const override;
  bool UsesModes() const override { return dx_ == 0.0; }

  double seat_area() const { return a_s_; }
  double equivalent_mass() const { return m_eq_; }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  FlowLaw law_;
  double d_s_, a_s_, p_crack_, k_, m_eq_, b_, x_max_, k_c_, dx_, k_ff_, a_leak_, sin_a_, cos_a_, x0_, v0_, f_scale_;
  bool cone_;
  std::string name_;
};

}  // namespace hydromech::hydraulic
