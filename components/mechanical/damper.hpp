#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Linear damper f = d (v_b - v_a).
class Damper final : public core::Component<Damper> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Damper",
      .doc = "Linear damper f = d (ds_b/dt - ds_a/dt).",
      .ports = {{"a", core::Domain::kTranslational, "flange a"}, {"b", core::Domain::kTranslational, "flange b"}},
      .params = {{"d", "N s/m", "damping coefficient", core::kRequired, 0.0}}};

  explicit Damper(const core::Parameters& p) : Component(p), d_(p.Real("d")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T f = d_ * (x.across_dot(1) - x.across_dot(0));
    eq.through(0) = -f;
    eq.through(1) = f;
  }

 private:
  double d_;
};

}  // namespace hydromech::mechanical
