#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// On-delay timer (a PLC's TON): y = 1 once the input u has been true (u > threshold)
/// for T without a break; y = 0 at once when u goes false. Modes: `state` (0 idle: u
/// false; 1 timing: u true, y = 0; 2 elapsed: y = 1) and `t_start` (when u became true,
/// set at the event). Guards, positive while the held state is valid:
///   idle: threshold - u   timing: min(u - threshold, t_start + T - t)   elapsed: u - threshold
/// An input already true at the start (and where the modes are chosen from a state: the
/// steady state, a re-hold) counts as true for ever: y = 1 at once.
class OnDelay final : public logic::Timer<OnDelay> {
 public:
  static constexpr core::SignalIn kU{0, "u", "boolean input"};
  static constexpr core::SignalOut kY{1, "y", "1 once u has been true for T"};
  static constexpr core::ModeId kState{0, "state", "0 idle (u false), 1 timing (u true, y = 0), 2 elapsed (y = 1)"};
  static constexpr core::ModeId kStart{1, "t_start", "time u became true [s]"};
  static inline const core::RealParam kT = core::Real("T", "s", "delay").Positive();
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.OnDelay",
      .doc = "On-delay timer: y = 1 once u has been true (> threshold) for T, y = 0 as soon as u is false; "
             "switched at events. An input true at the start counts as true for ever.",
      .ports = {kU, kY},
      .params = {kT, kThreshold},
      .modes = {kState, kStart}};

  explicit OnDelay(const core::Parameters& p) : Timer(p) {}

  template <typename T>
  static T Guard(logic::TimerState s, const T& u, double time_left) {
    if (s == logic::kIdle) return -u;
    return s == logic::kTiming ? core::Min(u, T(time_left)) : u;
  }
  static bool High(logic::TimerState s) { return s == logic::kDone; }
};

}  // namespace hydromech::signal
