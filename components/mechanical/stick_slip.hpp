#pragma once
// Stick-slip friction shared by mechanical.Friction and brake.Disc (docs/events.md).
// Two modes of the owning component: `state` (0 stick, +1 slipping with v > 0, -1 with
// v < 0) and `anchor` (the relative position where the contact stuck).
//   slip:  f = state Fk                          valid while state v > 0
//   stick: f = k (r - anchor) + d v              valid while |f| < Fs
// r: relative position, v = dr/dt; f has the sign of a damper force (it opposes v).
// Stick is the tangential stiffness of the contact around the position where it
// stuck: a load below Fs is held with the elastic deflection f/k and no creep.
// Entering stick keeps f continuous (anchor = r - (state Fk (1 - 1e-6) - d v) / k); breaking away
// slips in the direction of f.
#include <cmath>

#include "core/component.hpp"

namespace hydromech::mechanical {

struct StickSlip {
  double k = 1e8;  // stick stiffness
  double d = 1e4;  // stick damping
  // The owner's mode handles: StickSlip{.k = ..., .d = ..., .state = kState, .anchor = kAnchor}.
  // The defaults are the layout both owners declare (state first, then anchor).
  core::ModeId state{0, "state"};
  core::ModeId anchor{1, "anchor"};
  static constexpr double kEntryMargin = 1e-6;
  static constexpr double kStickTolerance = 1e-12;  // [m or rad] of deflection

  template <typename T>
  T Force(const core::Locals<T>& x, const T& r, const T& v, const T& Fk, const T& Fs, const T& free_force) const {
    if (x.mode_free(state)) return free_force;  // steady state, linearisation, sliding: the regularised law
    const double s = x.Mode(state, 0.0);
    if (s != 0.0) {
      x.Guard(state, s * v);
      return s * Fk;
    }
    const T f = k * (r - x.Mode(anchor, 0.0)) + d * v;
    // A picometre of stick deflection past the capacity: a contact without capacity (a brake
    // with no clamping force) entered at rest with f = 0 would otherwise sit on its guard
    // and flip between stick and slip without end.
    x.Guard(state, Fs - abs(f) + kStickTolerance * k);
    return f;
  }
  /// Modes at a state: slipping where |v| is above v_rest, else stuck with f = 0.
  void Initial(double r, double v, double v_rest, double* modes) const {
    modes[state.index] = std::abs(v) > v_rest ? (v > 0.0 ? 1.0 : -1.0) : 0.0;
    modes[anchor.index] = r;
  }
  /// At an event of `state`: slip -> stick (f continuous), stick -> slip along f.
  void Event(double r, double v, double Fk, const bool* crossed, double* modes) const {
    if (!crossed[state.index]) return;
    const double s = modes[state.index];
    if (s != 0.0) {
      // f continuous, a hair inside the static force: with Fs = Fk the stick guard
      // Fs - |f| would start at round-off (k r eps) and a contact at rest would flip.
      // The damping term too: v at the located root is round-off, but d v can exceed the
      // margin of a small Fk, and the contact would flip between stick and slip.
      modes[state.index] = 0.0;
      modes[anchor.index] = r - (s * Fk * (1.0 - kEntryMargin) - d * v) / k;
      return;
    }
    const double f = k * (r - modes[anchor.index]) + d * v;
    modes[state.index] = f > 0.0 ? 1.0 : -1.0;
  }
};

}  // namespace hydromech::mechanical
