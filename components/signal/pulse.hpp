#pragma once
#include "components/signal/logic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Pulse timer (a monostable, a PLC's TP): a rising edge of the input u (through
/// threshold) gives y = 1 for T, then 0. Not retriggerable: edges during the pulse are
/// ignored, and an input still true when the pulse ends must fall before the next edge
/// counts. Modes: `state` (0 idle: u false; 1 pulse: y = 1; 2 done: u still true after
/// the pulse) and `t_start` (the edge's time, set at the event). Guards, positive while
/// the held state is valid:
///   idle: threshold - u   pulse: t_start + T - t   done: u - threshold
/// There is no edge at the start: an input already true there (or where the modes are
/// chosen from a state: the steady state, a re-hold) is `done`, y = 0.
class Pulse final : public logic::Timer<Pulse> {
 public:
  static constexpr core::SignalIn kU{0, "u", "boolean input (its rising edges trigger)"};
  static constexpr core::SignalOut kY{1, "y", "1 for T after a rising edge of u"};
  static constexpr core::ModeId kState{0, "state", "0 idle (u false), 1 pulse (y = 1), 2 done (u still true)"};
  static constexpr core::ModeId kStart{1, "t_start", "time of the edge that started the pulse [s]"};
  static inline const core::RealParam kT = core::Real("T", "s", "pulse length").Positive();
  static inline const core::RealParam kThreshold = logic::kThreshold;
  static inline const core::Declaration kDeclaration{
      .type = "signal.Pulse",
      .doc = "Pulse timer (monostable): y = 1 for T after a rising edge of u (through threshold), then 0; "
             "not retriggerable; switched at events. No edge at the start.",
      .ports = {kU, kY},
      .params = {kT, kThreshold},
      .modes = {kState, kStart}};

  explicit Pulse(const core::Parameters& p) : Timer(p) {}

  template <typename T>
  static T Guard(logic::TimerState s, const T& u, double time_left) {
    if (s == logic::kIdle) return -u;
    return s == logic::kTiming ? T(time_left) : u;
  }
  static bool High(logic::TimerState s) { return s == logic::kTiming; }
};

}  // namespace hydromech::signal
