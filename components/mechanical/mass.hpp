#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Sliding mass: v = ds/dt, m dv/dt = sum of forces on the flange (through = m dv/dt).
class Mass final : public core::Component<Mass> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Mass",
      .doc = "Sliding mass m: v = ds/dt, m dv/dt = sum of the forces acting on its flange.",
      .ports = {{"flange", core::Domain::kTranslational, "the mass's position"}},
      .params = {{"m", "kg", "mass", core::kRequired, 0.0},
                 core::OptionalReal("s0", "m", "start position (init given)"),
                 {"v0", "m/s", "start velocity (init given)", 0.0}},
      .vars = {{"v", "m/s", "velocity", 1e-2}}};

  explicit Mass(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(0) = x.var(0) - x.across_dot(0);
    eq.through(0) = m_ * x.var_dot(0);
  }
  void Start(double* y, double* yp) const override;

 private:
  double m_, s0_, v0_;
};

}  // namespace hydromech::mechanical
