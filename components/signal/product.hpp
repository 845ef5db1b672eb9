#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Product y = u1 u2 (smooth: a drive torque gated to zero by a boolean at an
/// emergency stop).
class Product final : public core::Component<Product> {
 public:
  static constexpr core::SignalIn kU1{0, "u1", "factor 1"};
  static constexpr core::SignalIn kU2{1, "u2", "factor 2"};
  static constexpr core::SignalOut kY{2, "y", "u1 u2"};
  static inline const core::Declaration kDeclaration{
      .type = "signal.Product", .doc = "Product: y = u1 u2.", .ports = {kU1, kU2, kY}, .params = {}};

  explicit Product(const core::Parameters& p) : Component(p) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - x.in(kU1) * x.in(kU2);
  }
  void DeclarePattern(core::Pattern& p) const override {
    p.None(kU1);  // the input slots carry no equation
    p.None(kU2);
    p.Only(kY, {kY, kU1, kU2});
  }
};

}  // namespace hydromech::signal
