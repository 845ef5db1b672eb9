#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Force source pushing its flange in +s: through = -F (F from the signal input when connected).
class ForceSource final : public core::Component<ForceSource> {
 public:
  enum { kFlange, kIn };
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.ForceSource",
      .doc = "Force F on the flange in the +s direction; F from the signal input F_in [N] when connected.",
      .ports = {{"flange", core::Domain::kTranslational, "where the force acts"},
                {"F_in", core::Domain::kSignalIn, "force [N]", true}},
      .params = {{"F", "N", "force when F_in is not connected", 0.0}}};

  explicit ForceSource(const core::Parameters& p) : Component(p), F_(p.Real("F")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(kFlange) = -(Connected(kIn) ? x.in(kIn) : T(F_));
  }

 private:
  double F_;
};

}  // namespace hydromech::mechanical
