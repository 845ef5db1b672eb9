#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Signal selector: y = u1 while the boolean ctrl is true (> threshold), else y = u2.
/// The selection is the mode `first`, switched at events where ctrl crosses the
/// threshold (guard ctrl - threshold while u1 is selected, threshold - ctrl while u2 is).
class Switch final : public core::Component<Switch> {
 public:
  static constexpr core::SignalIn kU1{0, "u1", "selected while ctrl is true"};
  static constexpr core::SignalIn kU2{1, "u2", "selected while ctrl is false"};
  static constexpr core::SignalIn kCtrl{2, "ctrl", "boolean selector"};
  static constexpr core::SignalOut kY{3, "y", "the selected input"};
  static constexpr core::ModeId kFirst{0, "first", "1 while ctrl is true (y = u1)"};
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.Switch",
      .doc = "Selector: y = u1 while ctrl is true (> threshold), else u2; the selection switches at events.",
      .ports = {kU1, kU2, kCtrl, kY},
      .params = {kThreshold},
      .modes = {kFirst}};

  explicit Switch(const core::Parameters& p) : Component(p), threshold_(p.Get(kThreshold)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const bool first = x.Switch(kFirst, x.in(kCtrl) - threshold_);
    eq.output(kY) = x.out(kY) - (first ? x.in(kU1) : x.in(kU2));
  }
  void DeclarePattern(core::Pattern& p) const override { logic::OutputPattern(p, kY, {kU1, kU2, kCtrl}); }

 private:
  double threshold_;
};

}  // namespace hydromech::signal
