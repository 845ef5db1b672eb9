#pragma once
#include <cmath>

#include "core/component.hpp"

namespace hydromech::signal {

/// Constant signal y = k.
class Constant final : public core::Component<Constant> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kK = core::Real("k", "", "value (SI of whatever it drives)");
  static inline const core::Declaration kDeclaration{
      .type = "signal.Constant", .doc = "Constant signal y = k.", .ports = {kY}, .params = {kK}};

  explicit Constant(const core::Parameters& p) : Component(p), k_(p.Get(kK)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - k_;
  }
  void Start(core::StartValues& s) const override { s.out(kY) = k_; }
  double OutputNominal(int) const override { return k_ != 0.0 ? std::abs(k_) : 1.0; }

 private:
  double k_;
};

}  // namespace hydromech::signal
