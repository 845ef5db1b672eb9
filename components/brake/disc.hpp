#pragma once
#include "components/mechanical/stick_slip.hpp"
#include "core/component.hpp"

namespace hydromech::brake {

/// Brake disc of one caliper: the clamping force FC of a caliper half (the normal force
/// on each of the two disc surfaces, signal input, e.g. a BrakeLining's output F) gives
///   FB = 2 mu FC                (2.3)
///   TB = FB (DB - wl)/2         (2.4)
/// acting against the rotation w = dphi/dt of the flange (the drum or pulley); through =
/// the friction torque, with the sign of w like a damper. FC < 0 counts as 0.
///  model "stick-slip" (default, events; components/mechanical/stick_slip.hpp):
///    slip:  through = TB sign(w)                           until w falls to zero
///    stick: through = k_stick (phi - phi_stuck) + d_stick w  until |through| reaches
///           (mu_s/mu) TB, the static capacity: a held drum does not creep (thesis 1.2.3,
///           the holding requirement); beyond the capacity it slips with TB.
///    Steady state and linearisation use the tanh law.
///  model "tanh": through = TB tanh(w / w_eps), a damper TB/w_eps for |w| << w_eps (creeps).
/// "count": N on the instance gives N identical calipers.
class Disc final : public core::Component<Disc> {
 public:
  static constexpr core::RotationalPort kFlange{0, "flange", "drum or pulley carrying the disc"};
  static constexpr core::SignalIn kFC{1, "FC", "clamping force of a caliper half [N]"};
  static constexpr core::ModeId kState{0, "state", "0 stuck, +1 / -1 slipping with w > 0 / w < 0"};
  static constexpr core::ModeId kAnchor{1, "anchor", "angle phi where the disc stuck [rad]"};
  static inline const core::RealParam kMu =
      core::Real("mu", "1", "lining-disc (kinetic) friction coefficient").NonNegative();
  static inline const core::RealParam kMuS =
      core::Real("mu_s", "1", "static friction coefficient, >= mu (default mu)").NonNegative().Optional();
  static inline const core::RealParam kDB = core::Real("DB", "m", "brake disc diameter").Positive();
  static inline const core::RealParam kWl =
      core::Real("wl", "m", "lining width (table 4.3)").Default(0.300).NonNegative();
  static inline const core::RealParam kWEps =
      core::Real("w_eps", "rad/s", "regularisation speed of the tanh law").Default(1e-3).Positive();
  static inline const core::RealParam kKStick =
      core::Real("k_stick", "N m/rad", "torsional stiffness of the stuck contact").Default(1e9).Positive();
  static inline const core::RealParam kDStick =
      core::Real("d_stick", "N m s/rad", "torsional damping of the stuck contact").Default(1e6).NonNegative();
  static inline const core::TextParam kModel =
      core::Text("model", "stick-slip or tanh").Default("stick-slip").OneOf({"stick-slip", "tanh"});
  static inline const core::Declaration kDeclaration{
      .type = "brake.Disc",
      .doc = "Disc brake torque of one caliper: FB = 2 mu FC (2.3), TB = FB (DB - wl)/2 (2.4) against the rotation "
             "w = dphi/dt (through = friction torque, sign of w). \"stick-slip\" (default, events): slip TB sign(w) "
             "until w = 0; stick k_stick (phi - phi_stuck) + d_stick w until it reaches the static capacity "
             "(mu_s/mu) TB (no creep). \"tanh\": TB tanh(w/w_eps). FC: clamping force of one caliper half "
             "(signal input, e.g. mechanical.BrakeLining F; negative values count as 0). count N: N calipers.",
      .ports = {kFlange, kFC},
      .params = {kMu, kMuS, kDB, kWl, kWEps, kKStick, kDStick, kModel},
      .modes = {kState, kAnchor}};

  explicit Disc(const core::Parameters& p);

  /// TB per unit clamping force: 2 mu (DB - wl)/2.
  double lever() const { return lever_; }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T torque = lever_ * Max(x.in(kFC), T(0.0));
    const T w = x.phi_dot(kFlange);
    const T tanh_law = torque * tanh(w / w_eps_);
    eq.torque(kFlange) =
        stick_slip_ ? law_.Force(x, x.phi(kFlange), w, torque, static_ratio_ * torque, tanh_law) : tanh_law;
  }
  void InitialModes(const core::Locals<double>& x, const double*, double* modes) const override;
  bool UsesModes() const override { return stick_slip_; }
  void OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const override;

 private:
  double lever_, w_eps_, static_ratio_;
  bool stick_slip_;
  mechanical::StickSlip law_;
};

}  // namespace hydromech::brake
