#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Coulomb friction between two flanges, regularised so IDA can integrate it:
///   f = Fc tanh(v / v_eps),  v = ds_b/dt - ds_a/dt
/// (through(a) = -f, through(b) = f, as a damper). |f| reaches 0.76 Fc at |v| = v_eps and
/// Fc for |v| >> v_eps; below v_eps it is a viscous damper of rate Fc/v_eps, so there is
/// no true sticking: a constant force below Fc creeps at a speed of order v_eps.
class Friction final : public core::Component<Friction> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Friction",
      .doc = "Regularised Coulomb friction f = Fc tanh(v/v_eps), v = ds_b/dt - ds_a/dt (through(a) = -f, "
             "through(b) = f); a viscous damper Fc/v_eps for |v| << v_eps, so sticking is a slow creep.",
      .ports = {{"a", core::Domain::kTranslational, "flange a"}, {"b", core::Domain::kTranslational, "flange b"}},
      .params = {{"Fc", "N", "Coulomb friction force", core::kRequired, 0.0},
                 {"v_eps", "m/s", "regularisation velocity", 1e-4, 0.0}}};

  explicit Friction(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T f = Fc_ * tanh((x.across_dot(1) - x.across_dot(0)) / v_eps_);
    eq.through(0) = -f;
    eq.through(1) = f;
  }

 private:
  double Fc_, v_eps_;
};

}  // namespace hydromech::mechanical
