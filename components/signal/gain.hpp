#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Gain y = k u.
class Gain final : public core::Component<Gain> {
 public:
  enum { kU, kY };
  static inline const core::Declaration kDeclaration{
      .type = "signal.Gain",
      .doc = "Gain: y = k u.",
      .ports = {{"u", core::Domain::kSignalIn, "input"}, {"y", core::Domain::kSignalOut, "output"}},
      .params = {{"k", "", "gain (SI of y per SI of u)", core::kRequired}}};

  explicit Gain(const core::Parameters& p) : Component(p), k_(p.Real("k")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.in(kY) - k_ * x.in(kU);
  }

 private:
  double k_;
};

}  // namespace hydromech::signal
