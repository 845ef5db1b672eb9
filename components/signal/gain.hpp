#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Gain y = k u.
class Gain final : public core::Component<Gain> {
 public:
  static constexpr core::SignalIn kU{0, "u", "input"};
  static constexpr core::SignalOut kY{1, "y", "output"};
  static inline const core::RealParam kK = core::Real("k", "", "gain (SI of y per SI of u)");
  static inline const core::Declaration kDeclaration{
      .type = "signal.Gain", .doc = "Gain: y = k u.", .ports = {kU, kY}, .params = {kK}};

  explicit Gain(const core::Parameters& p) : Component(p), k_(p.Get(kK)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - k_ * x.in(kU);
  }

 private:
  double k_;
};

}  // namespace hydromech::signal
