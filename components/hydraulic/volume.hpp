#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Lumped hydraulic volume with the fluid's effective bulk modulus
/// (continuity 3.107 with dV/dt = 0; beta_e from 3.49 with entrained air):
///   (V / beta_e(p)) * dp/dt = q_a
/// Port: a (pressure p [Pa], flow q [m^3/s], positive into the volume).
class Volume final : public core::Component<Volume> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "connection"};
  static inline const core::RealParam kV = core::Real("V", "m^3", "fluid volume").Positive();
  static inline const core::RealParam kP0 = core::Real("p0", "Pa", "start pressure (init given)").Optional();
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Volume",
      .doc = "Lumped volume: (V / beta_e(p)) dp/dt = q (3.107), beta_e of the fluid (3.49).",
      .ports = {kA},
      .params = {kV, kP0},
      .uses_fluid = true};

  explicit Volume(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(kA) = V_ / fluid_->EffectiveBulkModulus(x.p(kA)) * x.p_dot(kA);
  }
  void Start(core::StartValues& s) const override { s.p(kA) = p0_; }  // NaN when not given: no opinion

 private:
  double V_;
  double p0_;
  std::shared_ptr<const core::Fluid> fluid_;  // shared by all volumes of the fluid
};

}  // namespace hydromech::hydraulic
