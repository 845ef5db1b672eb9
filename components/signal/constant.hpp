#pragma once
#include <cmath>

#include "core/component.hpp"

namespace hydromech::signal {

/// Constant signal y = k.
class Constant final : public core::Component<Constant> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "signal.Constant",
      .doc = "Constant signal y = k.",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"k", "", "value (SI of whatever it drives)", core::kRequired}}};

  explicit Constant(const core::Parameters& p) : Component(p), k_(p.Real("k")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(0) = x.in(0) - k_;
  }
  void Start(double* y, double*) const override { y[0] = k_; }
  double OutputNominal(int) const override { return k_ != 0.0 ? std::abs(k_) : 1.0; }

 private:
  double k_;
};

}  // namespace hydromech::signal
