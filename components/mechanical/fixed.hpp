#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Fixed flange: s = s0; the reaction force f is an internal unknown, through = -f.
class Fixed final : public core::Component<Fixed> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Fixed",
      .doc = "Fixed flange at position s0; delivers the reaction force f.",
      .ports = {{"flange", core::Domain::kTranslational, "the fixed point"}},
      .params = {{"s0", "m", "position", 0.0}},
      .vars = {{"f", "N", "reaction force on the flange", 1e3}}};

  explicit Fixed(const core::Parameters& p) : Component(p), s0_(p.Real("s0")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(0) = (x.across(0) - s0_) / 1e-3;  // scaled to mm
    eq.through(0) = -x.var(0);
  }
  void Start(double* y, double*) const override { y[0] = s0_; }
  // The position equation reads s only; the reaction is f only.
  bool MayDepend(int r, int c) const override { return r == 0 ? c == 1 : c == 0; }

 private:
  double s0_;
};

}  // namespace hydromech::mechanical
