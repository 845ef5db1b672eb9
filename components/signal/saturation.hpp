#pragma once
#include "core/component.hpp"

namespace hydromech::signal {

/// Saturation y = min(max(u, lower), upper). Events: modes `upper` (u >= upper) and
/// `lower` (u <= lower), so each step stays on one branch (y = u or y = the limit).
class Saturation final : public core::Component<Saturation> {
 public:
  static constexpr core::SignalIn kU{0, "u", "input"};
  static constexpr core::SignalOut kY{1, "y", "output"};
  static constexpr core::ModeId kUpper{0, "upper", "1 while the output is held at the upper limit"};
  static constexpr core::ModeId kLower{1, "lower", "1 while the output is held at the lower limit"};
  static inline const core::RealParam kLowerLimit = core::Real("lower", "", "lower limit").Default(-core::kInf);
  static inline const core::RealParam kUpperLimit = core::Real("upper", "", "upper limit").Default(core::kInf);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Saturation",
      .doc = "Saturation: y = u limited to [lower, upper] (either may be infinite).",
      .ports = {kU, kY},
      .params = {kLowerLimit, kUpperLimit},
      .modes = {kUpper, kLower}};

  explicit Saturation(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - core::Limit(x, x.in(kU), lower_, upper_, kUpper, kLower);
  }
  double OutputNominal(int) const override;  // the larger finite limit

 private:
  double lower_, upper_;
};

}  // namespace hydromech::signal
