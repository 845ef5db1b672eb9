#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Logical AND of two or three boolean inputs: the mode `high` is on while u1, u2 (and
/// u3 when connected) are all true (> threshold), y = high. Its guard is
///   g = min(u1, u2, u3) - threshold   (on while g > 0)
/// so the output changes only at events, where g crosses zero.
class And final : public core::Component<And> {
 public:
  static constexpr core::SignalIn kU1{0, "u1", "boolean input 1"};
  static constexpr core::SignalIn kU2{1, "u2", "boolean input 2"};
  static constexpr core::SignalIn kU3 =
      core::SignalIn{2, "u3", "boolean input 3 (left open: counts as true)"}.Optional();
  static constexpr core::SignalOut kY{3, "y", "1 while every connected input is true"};
  static constexpr core::ModeId kHigh{0, "high", "1 while every connected input is true"};
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.And",
      .doc = "Logical AND: y = 1 while u1, u2 (and u3 when connected) are all true (> threshold); "
             "switched at events.",
      .ports = {kU1, kU2, kU3, kY},
      .params = {kThreshold},
      .modes = {kHigh}};

  explicit And(const core::Parameters& p) : Component(p), threshold_(p.Get(kThreshold)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    T g = core::Min(x.in(kU1), x.in(kU2));
    if (Connected(kU3)) g = core::Min(g, x.in(kU3));
    eq.output(kY) = x.out(kY) - logic::Level(x.Switch(kHigh, g - threshold_));
  }
  void DeclarePattern(core::Pattern& p) const override { logic::OutputPattern(p, kY, {kU1, kU2, kU3}); }

 private:
  double threshold_;
};

}  // namespace hydromech::signal
