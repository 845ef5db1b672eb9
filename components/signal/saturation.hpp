#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Saturation y = min(max(u, lower), upper). Continuous with a kink at each limit; not
/// regularised (an algebraic output: the Jacobian entry switches between 1 and 0).
class Saturation final : public core::Component<Saturation> {
 public:
  enum { kU, kY };
  static inline const core::Declaration kDeclaration{
      .type = "signal.Saturation",
      .doc = "Saturation: y = u limited to [lower, upper] (either may be infinite).",
      .ports = {{"u", core::Domain::kSignalIn, "input"}, {"y", core::Domain::kSignalOut, "output"}},
      .params = {{"lower", "", "lower limit", -core::kInf}, {"upper", "", "upper limit", core::kInf}}};

  explicit Saturation(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.in(kY) - Clamp(x.in(kU), lower_, upper_);
  }
  double OutputNominal(int) const override;  // the larger finite limit

 private:
  double lower_, upper_;
};

}  // namespace hydromech::signal
