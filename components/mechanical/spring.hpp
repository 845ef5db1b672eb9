#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Linear spring between flanges a and b (Modelica convention):
///   f = c (s_b - s_a - s_rel0), through(a) = -f, through(b) = f.
class Spring final : public core::Component<Spring> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Spring",
      .doc = "Linear spring f = c (s_b - s_a - s_rel0); f > 0 in tension.",
      .ports = {{"a", core::Domain::kTranslational, "flange a"}, {"b", core::Domain::kTranslational, "flange b"}},
      .params = {{"c", "N/m", "stiffness", core::kRequired, 0.0}, {"s_rel0", "m", "unstretched length", 0.0}}};

  explicit Spring(const core::Parameters& p) : Component(p), c_(p.Real("c")), s_rel0_(p.Real("s_rel0")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T f = c_ * (x.across(1) - x.across(0) - s_rel0_);
    eq.through(0) = -f;
    eq.through(1) = f;
  }

 private:
  double c_, s_rel0_;
};

}  // namespace hydromech::mechanical
