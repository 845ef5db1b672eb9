#pragma once
#include <cmath>

#include "components/hoist/traction.hpp"
#include "core/component.hpp"

namespace hydromech::hoist {

/// Friction (Koepe) pulley with its rotor and gear as one rigid body, radius r, the head
/// ropes' ends at the rim (side1 goes down when phi grows, +s = down):
///   w = dphi/dt
///   J dw/dt = (torques on hub) + r (T1 - T2)       through(hub) = J dw/dt - r (T1 - T2)
///   ds_side1/dt = r w - d1/tau_k,  d1 = s_side1 - r (phi - phi0)   (T1, T2: the constraint
///   ds_side2/dt = -r w - d2/tau_k, d2 = s_side2 + r (phi - phi0)    forces; tau_k = 1 s)
///   through(side1) = T1, through(side2) = T2       (the ropes pull the rim down)
///   margin = exp(mu_r alpha) - T_high / T_low      (Euler-Eytelwein; traction.hpp floors
///                                                   T_low at T_floor: slack -> very negative)
/// The kinematics s_side1 = r (phi - phi0), s_side2 = -r (phi - phi0) are imposed on the
/// velocities, from the start values phi = phi0, s_side = 0 (which Start gives): a rope's
/// damping and end mass read ds/dt at the rim, and a position constraint there would make
/// the DAE index 3. The drift terms d/tau_k vanish on the exact solution (d = 0 from the
/// start values) and only pull round-off back; they also pin the rim positions where only
/// their velocities would be known: the steady motion of "init": "steady" (y' given) would
/// leave them free. A mass rigidly on the rim (the rope on the tread) belongs in J as r^2 m.
class Pulley final : public core::Component<Pulley> {
 public:
  static constexpr core::RotationalPort kHub{0, "hub", "motor torque and brake discs"};
  static constexpr core::TranslationalPort kSide1{1, "side1", "rope end at the rim, down when phi grows"};
  static constexpr core::TranslationalPort kSide2{2, "side2", "rope end at the rim, up when phi grows"};
  static constexpr core::SignalOut kT1Out{3, "T1", "rope tension on side 1 [N]"};
  static constexpr core::SignalOut kT2Out{4, "T2", "rope tension on side 2 [N]"};
  static constexpr core::SignalOut kMargin{5, "margin", "slip margin exp(mu_r alpha) - T_high/T_low [1]"};
  static constexpr core::SignalOut kWOut{6, "w", "angular velocity (encoder) [rad/s]"};
  static constexpr core::Var kW{0, "omega", "rad/s", "angular velocity", 1.0};
  static constexpr core::Var kT1{1, "T1_rim", "N", "rope force pulling the rim down on side 1", 1e5};
  static constexpr core::Var kT2{2, "T2_rim", "N", "rope force pulling the rim down on side 2", 1e5};
  static inline const core::RealParam kJ =
      core::Real("J", "kg m^2", "moment of inertia of pulley, rotor and gear").Positive();
  static inline const core::RealParam kR = core::Real("r", "m", "tread radius").Positive();
  static inline const core::RealParam kMu = kTreadMu;
  static inline const core::RealParam kAlpha = kWrapAngle;
  static inline const core::RealParam kTFloor = kTensionFloor;
  static inline const core::RealParam kW0 =
      core::Real("w0", "rad/s", "start angular velocity (init given)").Default(0.0);
  static inline const core::RealParam kPhi0 = core::Real("phi0", "rad", "start angle").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hoist.Pulley",
      .doc = "Friction (Koepe) pulley, rotor and gear as one body: J dw/dt = (hub torques) + r (T1 - T2), "
             "ds_side1/dt = r w, ds_side2/dt = -r w (T1, T2 the rope forces pulling the rim down, +s down); "
             "outputs T1, T2, w and the Euler-Eytelwein margin exp(mu_r alpha) - T_high/T_low "
             "(T_low floored at T_floor).",
      .ports = {kHub, kSide1, kSide2, kT1Out, kT2Out, kMargin, kWOut},
      .params = {kJ, kR, kMu, kAlpha, kTFloor, kW0, kPhi0},
      .vars = {kW, kT1, kT2}};

  explicit Pulley(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& w = x.var(kW);
    const T& t1 = x.var(kT1);
    const T& t2 = x.var(kT2);
    eq.internal(kW) = w - x.phi_dot(kHub);
    eq.torque(kHub) = J_ * x.var_dot(kW) - r_ * (t1 - t2);
    eq.force(kSide1) = t1;
    eq.force(kSide2) = t2;
    const T turned = r_ * (x.phi(kHub) - phi0_);
    eq.internal(kT1) = x.s_dot(kSide1) - r_ * w + (x.s(kSide1) - turned) / kDriftTime;
    eq.internal(kT2) = x.s_dot(kSide2) + r_ * w + (x.s(kSide2) + turned) / kDriftTime;
    eq.output(kT1Out) = x.out(kT1Out) - t1;
    eq.output(kT2Out) = x.out(kT2Out) - t2;
    eq.output(kMargin) = x.out(kMargin) - SlipMargin(t1, t2, euler_, t_floor_);
    eq.output(kWOut) = x.out(kWOut) - w;
  }
  void Start(core::StartValues& s) const override;
  void DeclarePattern(core::Pattern& p) const override;
  double OutputNominal(int port) const override { return port == kT1Out.index || port == kT2Out.index ? 1e5 : 1.0; }

  static constexpr double kDriftTime = 1.0;  // tau_k [s]

  /// exp(mu_r alpha), the largest tension ratio the tread holds.
  double euler() const { return euler_; }

 private:
  double J_, r_, euler_, t_floor_, w0_, phi0_;
};

}  // namespace hydromech::hoist
