#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Rotating inertia: w = dphi/dt, J dw/dt = sum of the torques on its flange (through = J dw/dt).
class Inertia final : public core::Component<Inertia> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Inertia",
      .doc = "Rotating inertia J: w = dphi/dt, J dw/dt = sum of the torques acting on its flange.",
      .ports = {{"flange", core::Domain::kRotational, "the inertia's angle"}},
      .params = {{"J", "kg m^2", "moment of inertia", core::kRequired, 0.0},
                 {"phi0", "rad", "start angle (init given)", 0.0},
                 {"w0", "rad/s", "start angular velocity (init given)", 0.0}},
      .vars = {{"w", "rad/s", "angular velocity", 1.0}}};

  explicit Inertia(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(0) = x.var(0) - x.across_dot(0);
    eq.through(0) = J_ * x.var_dot(0);
  }
  void Start(double* y, double* yp) const override;

 private:
  double J_, phi0_, w0_;
};

}  // namespace hydromech::mechanical
