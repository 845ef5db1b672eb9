#pragma once
#include "components/mechanical/stick_slip.hpp"
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Coulomb friction between two flanges, v = ds_b/dt - ds_a/dt, r = s_b - s_a
/// (through(a) = -f, through(b) = f, as a damper):
///  model "stick-slip" (default, events; components/mechanical/stick_slip.hpp):
///    slip:  f = Fc sign(v)                              until v falls to zero
///    stick: f = k_stick (r - r_stuck) + d_stick v       until |f| reaches Fs (breakaway)
///    A force below Fs is held with the elastic deflection f/k_stick and no creep.
///    Steady state and linearisation use the tanh law (f = 0 at rest).
///  model "tanh": f = Fc tanh(v / v_eps), a viscous damper Fc/v_eps for |v| << v_eps, so
///    sticking is a slow creep.
class Friction final : public core::Component<Friction> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "flange a"};
  static constexpr core::TranslationalPort kB{1, "b", "flange b"};
  static constexpr core::ModeId kState{0, "state", "0 stuck, +1 / -1 slipping with v > 0 / v < 0"};
  static constexpr core::ModeId kAnchor{1, "anchor", "relative position r where the contact stuck [m]"};
  static inline const core::RealParam kFc = core::Real("Fc", "N", "Coulomb (kinetic) friction force").NonNegative();
  static inline const core::RealParam kFs =
      core::Real("Fs", "N", "static (breakaway) friction force, >= Fc (default Fc)").NonNegative().Optional();
  static inline const core::RealParam kVEps =
      core::Real("v_eps", "m/s", "regularisation velocity of the tanh law").Default(1e-4).Positive();
  static inline const core::RealParam kKStick =
      core::Real("k_stick", "N/m", "tangential stiffness while stuck").Default(1e8).Positive();
  static inline const core::RealParam kDStick =
      core::Real("d_stick", "N s/m", "tangential damping while stuck").Default(1e4).NonNegative();
  static inline const core::TextParam kModel =
      core::Text("model", "stick-slip or tanh").Default("stick-slip").OneOf({"stick-slip", "tanh"});
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Friction",
      .doc = "Coulomb friction, v = ds_b/dt - ds_a/dt, r = s_b - s_a (through(a) = -f, through(b) = f). "
             "\"stick-slip\" (default, events): slip f = Fc sign(v) until v = 0; stick f = k_stick (r - r_stuck) + "
             "d_stick v until |f| = Fs (no creep below Fs). \"tanh\": f = Fc tanh(v/v_eps) (creeps).",
      .ports = {kA, kB},
      .params = {kFc, kFs, kVEps, kKStick, kDStick, kModel},
      .modes = {kState, kAnchor}};

  explicit Friction(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T v = x.s_dot(kB) - x.s_dot(kA);
    const T tanh_law = Fc_ * tanh(v / v_eps_);
    T f = tanh_law;
    if (stick_slip_ && Fs_ > 0.0) {
      f = law_.Force(x, x.s(kB) - x.s(kA), v, T(Fc_), T(Fs_), tanh_law);
    }
    eq.force(kA) = -f;
    eq.force(kB) = f;
  }
  void InitialModes(const core::Locals<double>& x, const double*, double* modes) const override;
  bool UsesModes() const override { return stick_slip_ && Fs_ > 0.0; }
  void OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const override;

 private:
  double Fc_, Fs_, v_eps_;
  bool stick_slip_;
  StickSlip law_;
};

}  // namespace hydromech::mechanical
