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
  enum { kA, kB };
  enum { kState, kAnchor };
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Friction",
      .doc = "Coulomb friction, v = ds_b/dt - ds_a/dt, r = s_b - s_a (through(a) = -f, through(b) = f). "
             "\"stick-slip\" (default, events): slip f = Fc sign(v) until v = 0; stick f = k_stick (r - r_stuck) + "
             "d_stick v until |f| = Fs (no creep below Fs). \"tanh\": f = Fc tanh(v/v_eps) (creeps).",
      .ports = {{"a", core::Domain::kTranslational, "flange a"}, {"b", core::Domain::kTranslational, "flange b"}},
      .params = {{"Fc", "N", "Coulomb (kinetic) friction force", core::kRequired, 0.0},
                 core::OptionalReal("Fs", "N", "static (breakaway) friction force, >= Fc (default Fc)", 0.0),
                 {"v_eps", "m/s", "regularisation velocity of the tanh law", 1e-4, 0.0},
                 {"k_stick", "N/m", "tangential stiffness while stuck", 1e8, 0.0},
                 {"d_stick", "N s/m", "tangential damping while stuck", 1e4, 0.0},
                 {"model", "", "stick-slip or tanh", core::kRequired, -core::kInf, core::kInf, core::ParamKind::kText,
                  "stick-slip"}},
      .modes = {{"state", "0 stuck, +1 / -1 slipping with v > 0 / v < 0"},
                {"anchor", "relative position r where the contact stuck [m]"}}};

  explicit Friction(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T v = x.across_dot(kB) - x.across_dot(kA);
    const T tanh_law = Fc_ * tanh(v / v_eps_);
    T f = tanh_law;
    if (stick_slip_ && Fs_ > 0.0) {
      f = law_.Force(x, x.across(kB) - x.across(kA), v, T(Fc_), T(Fs_), tanh_law);
    }
    eq.through(kA) = -f;
    eq.through(kB) = f;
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
