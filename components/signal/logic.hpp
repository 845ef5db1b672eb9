#pragma once
// Helpers of the logic blocks (signal.Comparator, OnDelay, Pulse, SRLatch, And, Or, Not,
// Switch): boolean signals are 0/1 doubles, an input is true above `threshold`. Their
// outputs change only at events: a mode held through each step and switched where its
// guard crosses zero; after an event the solver re-evaluates the guards and settles, so
// a chain of logic blocks switches at one instant (docs/events.md).
#include <initializer_list>

#include "core/component.hpp"

namespace hydromech::signal::logic {

/// The level above which a boolean input counts as true.
inline const core::RealParam kThreshold =
    core::Real("threshold", "", "a boolean input is true above this level").Default(0.5);

/// The 0/1 level of a boolean output.
inline double Level(bool b) { return b ? 1.0 : 0.0; }

/// A timer's state (signal.OnDelay, signal.Pulse: their mode `state`) since the input's
/// last edge; their mode `t_start` holds the time the timer started.
enum TimerState { kIdle = 0, kTiming = 1, kDone = 2 };

/// The timer's state as held, or `free_state` (decided by the input alone) when free.
template <typename T>
TimerState HeldState(const core::Locals<T>& x, core::ModeId state, TimerState free_state) {
  return static_cast<TimerState>(static_cast<int>(x.Mode(state, free_state)));
}

/// The time left of a timer of length `duration` started at the time held in mode `start`.
template <typename T>
double TimeLeft(const core::Locals<T>& x, core::ModeId start, double duration) {
  return x.Mode(start, x.time()) + duration - x.time();
}

/// A boolean output y, for a generic block: the output row reads y and, for the
/// network's bookkeeping, the inputs that decide it (their derivative is zero: they
/// enter through modes only).
inline void OutputPattern(core::Pattern& p, core::SignalOut y, std::initializer_list<core::Slot> inputs) {
  p.Only(y, {y});
  for (core::Slot u : inputs) {
    p.Add(y, u);
    p.None(u);  // an input slot carries no equation
  }
}

/// Base of the timers (signal.OnDelay, signal.Pulse): boolean input u, output y, modes
/// `state` (TimerState) and `t_start` (when the timer started, set at the event), a
/// length T and the threshold. Derived declares the handles kU, kY, kState, kStart, kT and
/// kThreshold, and supplies
///   static T Guard(TimerState s, const T& u, double time_left)   u = input - threshold
///   static bool High(TimerState s)                                the output in state s
/// Free (steady state, a released mode), the state follows the input: done while true.
template <typename Derived>
class Timer : public core::Component<Derived> {
 public:
  explicit Timer(const core::Parameters& p)
      : core::Component<Derived>(p), T_(p.Get(Derived::kT)), threshold_(p.Get(Derived::kThreshold)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T u = x.in(Derived::kU) - threshold_;
    const TimerState s = HeldState(x, Derived::kState, Value(u) > 0.0 ? kDone : kIdle);
    if (!x.mode_free(Derived::kState)) {
      x.Guard(Derived::kState, Derived::Guard(s, u, TimeLeft(x, Derived::kStart, T_)));
    }
    eq.output(Derived::kY) = x.out(Derived::kY) - Level(Derived::High(s));
  }
  /// At a state (the start, a re-hold): as if the input had been as it is for ever, done
  /// while true, else idle; the start time is now.
  void InitialModes(const core::Locals<double>& x, const double*, double* modes) const final {
    modes[Derived::kState.index] = x.in(Derived::kU) > threshold_ ? kDone : kIdle;
    modes[Derived::kStart.index] = x.time();
  }
  /// The state follows the guard that crossed: idle -> timing (u rose: the timer starts
  /// now); timing -> done (u still true: the time ran out) or idle (u fell); done -> idle.
  void OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const final {
    if (!crossed[Derived::kState.index]) return;
    const auto held = static_cast<TimerState>(static_cast<int>(modes[Derived::kState.index]));
    if (held == kIdle) modes[Derived::kStart.index] = x.time();
    const bool done = held == kTiming && x.in(Derived::kU) > threshold_;
    modes[Derived::kState.index] = held == kIdle ? kTiming : done ? kDone : kIdle;
  }
  void DeclarePattern(core::Pattern& p) const final { OutputPattern(p, Derived::kY, {Derived::kU}); }

 private:
  double T_, threshold_;
};

}  // namespace hydromech::signal::logic
