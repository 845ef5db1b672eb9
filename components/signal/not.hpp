#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Logical NOT: the mode `high` is on while u is false (g = threshold - u > 0), y = high;
/// the output changes only at events, where u crosses the threshold.
class Not final : public core::Component<Not> {
 public:
  static constexpr core::SignalIn kU{0, "u", "boolean input"};
  static constexpr core::SignalOut kY{1, "y", "1 while u is false"};
  static constexpr core::ModeId kHigh{0, "high", "1 while u is false"};
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.Not",
      .doc = "Logical NOT: y = 1 while u is false (<= threshold), else 0; switched at events.",
      .ports = {kU, kY},
      .params = {kThreshold},
      .modes = {kHigh}};

  explicit Not(const core::Parameters& p) : Component(p), threshold_(p.Get(kThreshold)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - logic::Level(x.Switch(kHigh, threshold_ - x.in(kU)));
  }
  void DeclarePattern(core::Pattern& p) const override { logic::OutputPattern(p, kY, {kU}); }

 private:
  double threshold_;
};

}  // namespace hydromech::signal
