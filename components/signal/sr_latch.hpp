#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Set-reset latch, reset dominant: the mode `q` switches on where `set` becomes true
/// while `reset` is false, and off where `reset` becomes true; with both true it is off.
/// y = q. Guards, positive while the held state is valid:
///   q = 1: threshold - reset      q = 0: max(threshold - set, reset - threshold)
/// Free (the start, the steady state): q = 1 where set is true and reset false, 0 where
/// reset is true, y0 where neither is.
class SRLatch final : public core::Component<SRLatch> {
 public:
  static constexpr core::SignalIn kSet{0, "set", "boolean: sets q"};
  static constexpr core::SignalIn kReset{1, "reset", "boolean: resets q (dominant)"};
  static constexpr core::SignalOut kY{2, "y", "the latched state q"};
  static constexpr core::ModeId kQ{0, "q", "the latched state: 1 from set until reset"};
  static inline const core::IntParam kY0 =
      core::Integer("y0", "start state where neither input is true").Default(0).AtLeast(0).AtMost(1);
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.SRLatch",
      .doc = "Set-reset latch, reset dominant: y = 1 from set becoming true (reset false) until reset is "
             "true; switched at events; starts at y0 where neither input is true.",
      .ports = {kSet, kReset, kY},
      .params = {kY0, kThreshold},
      .modes = {kQ}};

  explicit SRLatch(const core::Parameters& p) : Component(p), y0_(p.Get(kY0) == 1), threshold_(p.Get(kThreshold)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T set = x.in(kSet) - threshold_;
    const T reset = x.in(kReset) - threshold_;
    const bool free_on = Value(reset) <= 0.0 && (Value(set) > 0.0 || y0_);
    const bool q = x.Switch(kQ, free_on, T(-reset), core::Max(T(-set), reset));
    eq.output(kY) = x.out(kY) - logic::Level(q);
  }
  void DeclarePattern(core::Pattern& p) const override { logic::OutputPattern(p, kY, {kSet, kReset}); }

 private:
  bool y0_;
  double threshold_;
};

}  // namespace hydromech::signal
