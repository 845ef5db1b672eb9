#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Saturation y = min(max(u, lower), upper). Events: modes `upper` (u >= upper) and
/// `lower` (u <= lower), so each step stays on one branch (y = u or y = the limit).
class Saturation final : public core::Component<Saturation> {
 public:
  enum { kU, kY };
  static inline const core::Declaration kDeclaration{
      .type = "signal.Saturation",
      .doc = "Saturation: y = u limited to [lower, upper] (either may be infinite).",
      .ports = {{"u", core::Domain::kSignalIn, "input"}, {"y", core::Domain::kSignalOut, "output"}},
      .params = {{"lower", "", "lower limit", -core::kInf}, {"upper", "", "upper limit", core::kInf}},
      .modes = {{"upper", "1 while the output is held at the upper limit"},
                {"lower", "1 while the output is held at the lower limit"}}};

  explicit Saturation(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.in(kY) - core::Limit(x, x.in(kU), lower_, upper_, 0, 1);
  }
  double OutputNominal(int) const override;  // the larger finite limit

 private:
  double lower_, upper_;
};

}  // namespace hydromech::signal
