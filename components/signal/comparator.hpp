#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Comparator with hysteresis (a relay): the mode `high` switches on where u rises
/// through the level `on` and off where it falls through `off` (off <= on); between
/// them it keeps its state.
///   y = high     (y = 1 - high with invert = 1)
/// The levels are `on` and `off`, or `threshold` with a band `hysteresis` around it
/// (on = threshold + hysteresis/2, off = threshold - hysteresis/2). The output changes
/// only at events (guards u - off while high, on - u while low). Free (steady state, the
/// start): high where u > (on + off)/2.
class Comparator final : public core::Component<Comparator> {
 public:
  static constexpr core::SignalIn kU{0, "u", "compared signal"};
  static constexpr core::SignalOut kY{1, "y", "1 while high (0 with invert = 1)"};
  static constexpr core::ModeId kHigh{0, "high", "1 from u rising through `on` until it falls through `off`"};
  static inline const core::RealParam kOn = core::Real("on", "", "level where u rising switches high").Optional();
  static inline const core::RealParam kOff = core::Real("off", "", "level where u falling switches low").Optional();
  static inline const core::RealParam kThreshold =
      core::Real("threshold", "", "middle of the band (alternative to on, off)").Optional();
  static inline const core::RealParam kHysteresis =
      core::Real("hysteresis", "", "width of the band around threshold").Default(0.0).NonNegative();
  static inline const core::IntParam kInvert =
      core::Integer("invert", "1: y = 0 while high, 1 while low").Default(0).AtLeast(0).AtMost(1);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Comparator",
      .doc = "Comparator with hysteresis: y = 1 from u rising through `on` until u falls through `off` "
             "(or threshold +- hysteresis/2); invert = 1 swaps 0 and 1; switched at events.",
      .ports = {kU, kY},
      .params = {kOn, kOff, kThreshold, kHysteresis, kInvert},
      .modes = {kHigh},
      .alternatives = {core::OneOf({{"on", "off"}, {"threshold"}})}};

  explicit Comparator(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const bool high = x.Switch(kHigh, x.in(kU) - middle_, half_band_);
    eq.output(kY) = x.out(kY) - logic::Level(high != invert_);
  }
  void DeclarePattern(core::Pattern& p) const override { logic::OutputPattern(p, kY, {kU}); }

 private:
  double middle_, half_band_;
  bool invert_;
};

}  // namespace hydromech::signal
