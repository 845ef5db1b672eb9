#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Stack of Nd identical disc springs in series (Almen-Laszlo, thesis 3.130-3.137).
///   one disc (3.130):  F(s) = C (s/t) ((h0/t - s/t)(h0/t - s/(2t)) + 1),  C = 4 E t^4 / ((1-nu^2) alpha Do^2)
///   (3.131):           alpha = (1/pi) ((d-1)/d)^2 / ((d+1)/(d-1) - 2/ln d),  d = Do/Di
///   (3.134):           dF/ds = C/(2 t^3) (3 s^2 - 6 h0 s + 2 (t^2 + h0^2))
///   stack (3.133):     S = Nd s,  F_stack(S) = F(S/Nd),  k_stack = F'(S/Nd)/Nd
/// Flange a sits on the -s side, b on the +s side; the compression is
///   S = S_pre + (s_a - s_b)
/// and the stack pushes the flanges apart: a towards -s, b towards +s
/// (through(a) = F, through(b) = -F). In the caliper, a is the housing and b the
/// shoe, so the stack pushes the shoe towards the disc: S = s20 - x (3.144).
/// A stack cannot pull: F = 0 for S <= 0. The law holds up to the flat stack S = Nd h0.
/// Edge friction, DIN 2092 for series stacks (3.135-3.137): F/(1 -+ wR), the upper sign
/// while compressing. Two regularisations of the direction sign(dS/dt):
///  - "hysteresis" (default): a rate-independent (Dahl-type) direction state phi in [-1, 1],
///      s_eps dphi/dt = v - |v| phi - lambda phi,   v = dS/dt,   F/(1 - wR phi),
///    phi reaches +-1 within a few s_eps of travel whatever the speed, so a quasi-static
///    loop (figs. 3.43c, 4.2) has the full DIN band; lambda = 1e-9 m/s only makes the
///    state determined at rest (phi = 0 at a steady start) and fades it over s_eps/lambda.
///  - "tanh": F/(1 - wR tanh(v/v_eps)), no state, but the band needs |v| >> v_eps and
///    small v_eps makes the model stiff.
/// Event: mode `loaded` while S > 0 (the kink F = 0 at the unloaded stack). The |v| of
/// the hysteresis state stays inside the steps: a switch there fires at every sign
/// change of a quasi-static v's round-off (65 000 events on the static characteristic).
class DiscSpringStack final : public core::Component<DiscSpringStack> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "end on the -s side (pushed towards -s)"};
  static constexpr core::TranslationalPort kB{1, "b", "end on the +s side (pushed towards +s)"};
  static constexpr core::ModeId kLoaded{0, "loaded", "1 while the stack is compressed (S > 0)"};
  static inline const core::RealParam kE = core::Real("E", "Pa", "Young's modulus").Default(206e9).NonNegative();
  static inline const core::RealParam kNu =
      core::Real("nu", "1", "Poisson's ratio").Default(0.3).AtLeast(0.0).AtMost(0.5);
  static inline const core::RealParam kDo = core::Real("Do", "m", "outer diameter").Positive();
  static inline const core::RealParam kDi = core::Real("Di", "m", "inner diameter").Positive();  // < Do
  static inline const core::RealParam kH0 =
      core::Real("h0", "m", "free cone height of one disc (inner height minus t)").NonNegative();
  static inline const core::RealParam kT = core::Real("t", "m", "disc thickness").Positive();
  static inline const core::IntParam kNd =
      core::Integer("Nd", "number of discs in series").Default(1).AtLeast(1).AtMost(10000);
  static inline const core::RealParam kSPre =
      core::Real("s_pre", "m", "stack deflection at zero flange displacement (default 0)").Optional();
  static inline const core::RealParam kFPre =
      core::Real("F_pre", "N", "stack force at zero flange displacement (instead of s_pre)").NonNegative().Optional();
  static inline const core::RealParam kWR =
      core::Real("wR", "1", "DIN 2092 edge friction coefficient (0.03-0.05 for series C discs)")
          .Default(0.0)
          .AtLeast(0.0)
          .AtMost(0.5);
  static inline const core::RealParam kVEps =
      core::Real("v_eps", "m/s", "velocity scale of the friction direction tanh(v/v_eps)").Default(1e-4).Positive();
  static inline const core::TextParam kFrictionModel =
      core::Text("friction_model", "hysteresis (rate-independent state) or tanh")
          .Default("hysteresis")
          .OneOf({"hysteresis", "tanh"});
  static inline const core::RealParam kSEps =
      core::Real("s_eps", "m", "travel over which the hysteresis direction state settles").Default(1e-5).Positive();
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.DiscSpringStack",
      .doc = "Nd disc springs in series (Almen-Laszlo 3.130-3.134): F(s) = C (s/t)((h0/t - s/t)(h0/t - s/(2t)) + 1), "
             "C = 4 E t^4/((1-nu^2) alpha Do^2), alpha = (1/pi)((d-1)/d)^2/((d+1)/(d-1) - 2/ln d), d = Do/Di (3.131); "
             "stack F_stack(S) = F(S/Nd) (3.133), stiffness F'(S/Nd)/Nd with "
             "F'(s) = C/(2t^3)(3s^2 - 6 h0 s + 2(t^2 + h0^2)) (3.134). Compression S = S_pre + (s_a - s_b): a on the "
             "-s side, b on the +s side, the stack pushes them apart (through(a) = F, through(b) = -F); F = 0 for "
             "S <= 0 (no tension); valid up to the flat stack S = Nd h0. Preload: s_pre, or F_pre solved for "
             "F_stack(s_pre) = F_pre. Edge friction DIN 2092 (3.135-3.137): F/(1 - wR tanh(v/v_eps)), v = dS/dt, "
             "i.e. F/(1 - wR) while compressing and F/(1 + wR) while extending; off for wR = 0. friction_model "
             "\"hysteresis\" (default): rate-independent direction state s_eps phi' = v - |v| phi - 1e-9 phi, "
             "force F/(1 - wR phi); \"tanh\": phi = tanh(v/v_eps).",
      .ports = {kA, kB},
      .params = {kE, kNu, kDo, kDi, kH0, kT, kNd, kSPre, kFPre, kWR, kVEps, kFrictionModel, kSEps},
      .modes = {kLoaded},
      .alternatives = {core::OneOf({{"s_pre"}, {"F_pre"}}).Optional()}};

  explicit DiscSpringStack(const core::Parameters& p);

  /// Force of one disc at deflection s (3.130).
  template <typename T>
  T DiscForce(const T& s) const {
    const T r = s / t_;
    return coefficient_ * r * ((h_ - r) * (h_ - 0.5 * r) + 1.0);
  }
  /// Tangent stiffness of one disc (3.134).
  double DiscStiffness(double s) const {
    return coefficient_ / (2.0 * t_ * t_ * t_) * (3.0 * s * s - 6.0 * h0_ * s + 2.0 * (t_ * t_ + h0_ * h0_));
  }
  /// Force of the stack at stack deflection S (3.133); zero when unloaded.
  template <typename T>
  T StackForce(const T& S) const {
    if (S <= 0.0) return T(0.0);
    return DiscForce(S / static_cast<double>(nd_));
  }
  double StackStiffness(double S) const { return S <= 0.0 ? 0.0 : DiscStiffness(S / nd_) / nd_; }

  double alpha() const { return alpha_; }
  double coefficient() const { return coefficient_; }  // C of (3.130) [N]
  double preload() const { return s_pre_; }             // S_pre [m]

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T S = s_pre_ + x.s(kA) - x.s(kB);
    const bool loaded = x.Switch(kLoaded, S);
    if (x.guards_only()) return;
    T f = loaded ? DiscForce(S / static_cast<double>(nd_)) : T(0.0);
    const T v = x.s_dot(kA) - x.s_dot(kB);
    if (hysteresis_) {
      const T& phi = x.var(phi_);
      eq.internal(phi_) = (s_eps_ * x.var_dot(phi_) - (v - abs(v) * phi - kRelax * phi)) / 1e-3;
      f = f / (1.0 - wR_ * phi);
    } else if (wR_ > 0.0) {
      f = f / (1.0 - wR_ * tanh(v / v_eps_));
    }
    eq.force(kA) = f;
    eq.force(kB) = -f;
  }

 private:
  double t_, h0_, h_;  // h_ = h0/t
  int nd_;
  double alpha_, coefficient_;
  static constexpr double kRelax = 1e-9;  // m/s, see the class comment
  double wR_, v_eps_;
  double s_pre_;
  bool hysteresis_ = false;
  double s_eps_ = 0.0;
  core::VarId phi_{-1};  // the direction state, added when hysteresis_
};

}  // namespace hydromech::mechanical
