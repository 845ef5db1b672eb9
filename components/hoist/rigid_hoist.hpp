#pragma once
#include <cmath>

#include "components/hoist/traction.hpp"
#include "core/component.hpp"

namespace hydromech::hoist {

/// Friction hoist with rigid ropes as one rotating body on `hub` (brake discs, motor),
/// pulley inertia included; conveyance 1 goes down when phi grows (+s = down):
///   L1 = L1_0 + r (phi - phi0),  L2 = L2_0 - r (phi - phi0)    head rope lengths = depths
///   m_i = M_i + n_h m_h L_i + n_t m_t (H - L_i)               mass hanging on side i
///                                                             (tail loop to the depth H)
///   J_eq = J + r^2 (M1 + M2 + n_h m_h (L1 + L2) + n_t m_t (2 H - L1 - L2))   constant
///   w = dphi/dt,  J_eq dw/dt = (torques on hub) + g r (m1 - m2)
///                 through(hub) = J_eq dw/dt - g r (m1 - m2)
///   T1 = m1 (g - r dw/dt),  T2 = m2 (g + r dw/dt)             tensions at the pulley
///   margin = exp(mu_r alpha) - T_high / T_low  (traction.hpp, T_low floored at T_floor)
/// Balanced tail ropes (n_t m_t = n_h m_h) make m1 - m2 = M1 - M2 for every phi.
class RigidHoist final : public core::Component<RigidHoist> {
 public:
  static constexpr core::RotationalPort kHub{0, "hub", "pulley shaft: motor torque and brake discs"};
  static constexpr core::SignalOut kT1{1, "T1", "head rope tension at the pulley, side 1 [N]"};
  static constexpr core::SignalOut kT2{2, "T2", "head rope tension at the pulley, side 2 [N]"};
  static constexpr core::SignalOut kMargin{3, "margin", "slip margin exp(mu_r alpha) - T_high/T_low [1]"};
  static constexpr core::SignalOut kWOut{4, "w", "angular velocity (encoder) [rad/s]"};
  static constexpr core::SignalOut kZ1{5, "z1", "depth of conveyance 1 = L1 [m]"};
  static constexpr core::Var kW{0, "omega", "rad/s", "angular velocity", 1.0};
  static inline const core::RealParam kJ =
      core::Real("J", "kg m^2", "moment of inertia of pulley, rotor and gear").Positive();
  static inline const core::RealParam kR = core::Real("r", "m", "tread radius").Positive();
  static inline const core::RealParam kM1 =
      core::Real("M1", "kg", "conveyance 1 with its payload").NonNegative();
  static inline const core::RealParam kM2 =
      core::Real("M2", "kg", "conveyance 2 with its payload").NonNegative();
  static inline const core::IntParam kNh = core::Integer("n_h", "head ropes per side").Default(1).AtLeast(1).AtMost(100);
  static inline const core::RealParam kMh = core::Real("m_h", "kg/m", "mass per length of one head rope").NonNegative();
  static inline const core::IntParam kNt = core::Integer("n_t", "tail ropes").Default(1).AtLeast(0).AtMost(100);
  static inline const core::RealParam kMt =
      core::Real("m_t", "kg/m", "mass per length of one tail rope").Default(0.0).NonNegative();
  static inline const core::RealParam kL10 = core::Real("L1_0", "m", "head rope length of side 1 at phi0").NonNegative();
  static inline const core::RealParam kL20 = core::Real("L2_0", "m", "head rope length of side 2 at phi0").NonNegative();
  static inline const core::RealParam kH = core::Real("H", "m", "depth of the tail loop's bottom").Positive();
  static inline const core::RealParam kMu = kTreadMu;
  static inline const core::RealParam kAlpha = kWrapAngle;
  static inline const core::RealParam kTFloor = kTensionFloor;
  static inline const core::RealParam kW0 =
      core::Real("w0", "rad/s", "start angular velocity (init given)").Default(0.0);
  static inline const core::RealParam kPhi0 = core::Real("phi0", "rad", "start angle").Default(0.0);
  static inline const core::RealParam kG = core::Real("g", "m/s^2", "gravity").Default(9.81).NonNegative();
  static inline const core::Declaration kDeclaration{
      .type = "hoist.RigidHoist",
      .doc = "Friction hoist with rigid ropes on one shaft: J_eq dw/dt = (hub torques) + g r (m1 - m2), "
             "m_i = M_i + n_h m_h L_i + n_t m_t (H - L_i), L1 = L1_0 + r (phi - phi0), L2 = L2_0 - r (phi - phi0), "
             "J_eq = J + r^2 (M1 + M2 + n_h m_h (L1 + L2) + n_t m_t (2 H - L1 - L2)); outputs T1 = m1 (g - r w'), "
             "T2 = m2 (g + r w'), the Euler-Eytelwein margin, w, z1 = L1.",
      .ports = {kHub, kT1, kT2, kMargin, kWOut, kZ1},
      .params = {kJ, kR, kM1, kM2, kNh, kMh, kNt, kMt, kL10, kL20, kH, kMu, kAlpha, kTFloor, kW0, kPhi0, kG},
      .vars = {kW}};

  explicit RigidHoist(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& w = x.var(kW);
    const T a = r_ * x.var_dot(kW);  // acceleration of side 1, down
    const T travel = r_ * (x.phi(kHub) - phi0_);
    const T m1 = SideMass(M1_, L10_ + travel), m2 = SideMass(M2_, L20_ - travel);
    const T t1 = m1 * (g_ - a), t2 = m2 * (g_ + a);
    eq.internal(kW) = w - x.phi_dot(kHub);
    eq.torque(kHub) = J_eq_ * x.var_dot(kW) - g_ * r_ * (m1 - m2);
    eq.output(kT1) = x.out(kT1) - t1;
    eq.output(kT2) = x.out(kT2) - t2;
    eq.output(kMargin) = x.out(kMargin) - SlipMargin(t1, t2, euler_, t_floor_);
    eq.output(kWOut) = x.out(kWOut) - w;
    eq.output(kZ1) = x.out(kZ1) - (L10_ + travel);
  }
  void Start(core::StartValues& s) const override;
  double OutputNominal(int port) const override { return port == kT1.index || port == kT2.index ? 1e5 : 1.0; }

  double J_eq() const { return J_eq_; }

 private:
  /// M_i + head rope of length L + tail rope below, to the loop depth H.
  template <typename T>
  T SideMass(double conveyance, const T& L) const {
    return conveyance + head_per_length_ * L + tail_per_length_ * (H_ - L);
  }

  double r_, M1_, M2_, head_per_length_, tail_per_length_, L10_, L20_, H_, euler_, t_floor_, w0_, phi0_, g_, J_eq_;
};

}  // namespace hydromech::hoist
