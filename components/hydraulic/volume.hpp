#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Lumped hydraulic volume with the fluid's effective bulk modulus
/// (continuity 3.107 with dV/dt = 0; beta_e from 3.49 with entrained air):
///   (V / beta_e(p)) * dp/dt = q_a
/// Port: a (pressure p [Pa], flow q [m^3/s], positive into the volume).
class Volume final : public core::Component<Volume> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Volume",
      .doc = "Lumped volume: (V / beta_e(p)) dp/dt = q (3.107), beta_e of the fluid (3.49).",
      .ports = {{"a", core::Domain::kHydraulic, "connection"}},
      .params = {{"V", "m^3", "fluid volume", core::kRequired, 0.0},
                 core::OptionalReal("p0", "Pa", "start pressure (init given)")},
      .uses_fluid = true};

  explicit Volume(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(0) = V_ / fluid_.EffectiveBulkModulus(x.across(0)) * x.across_dot(0);
  }
  void Start(double* y, double* yp) const override;

 private:
  double V_;
  double p0_;
  core::Fluid fluid_;
};

}  // namespace hydromech::hydraulic
