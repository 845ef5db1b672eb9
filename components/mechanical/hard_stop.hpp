#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// One-sided end stop at a fixed position s_stop, blocking motion of its flange
/// towards side = -1 (-s) or side = +1 (+s). Penetration delta = side (s - s_stop);
/// contact force, pushing the flange away from the stop,
///   Fn = max(0, K delta + d ddelta/dt) for delta > 0, else 0
/// so the damping acts only in contact and never pulls. With side = -1, s_stop = -L,
/// d = 0 this is the caliper's rear stop max(0, -K (x + L)) (3.144).
/// Event: mode `contact` closes where delta rises through 0 and opens where the contact
/// force K delta + d ddelta/dt falls through 0; each branch is smooth inside a step.
class HardStop final : public core::Component<HardStop> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.HardStop",
      .doc = "One-sided stop at s_stop blocking motion towards side (-1: -s, +1: +s): penetration "
             "delta = side (s - s_stop), force Fn = max(0, K delta + d ddelta/dt) for delta > 0 (else 0) pushing the "
             "flange away from the stop (through = side Fn); damping only in contact, never pulling. The caliper's "
             "rear stop max(0, -K (x + L)) (3.144) is side = -1, s_stop = -L.",
      .ports = {{"flange", core::Domain::kTranslational, "the stopped flange"}},
      .params = {{"K", "N/m", "contact stiffness", core::kRequired, 0.0},
                 {"s_stop", "m", "position of the stop", 0.0},
                 {"side", "1", "-1: blocks motion towards -s (stop below), +1: towards +s", -1.0, -1.0, 1.0},
                 {"d", "N s/m", "contact damping", 0.0, 0.0}},
      .modes = {{"contact", "1 while the flange presses on the stop"}}};

  explicit HardStop(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T delta = side_ * (x.across(0) - s_stop_);
    const T fn = K_ * delta + d_ * side_ * x.across_dot(0);
    const bool contact = x.Switch(0, delta > 0.0 && fn > 0.0, fn, Max(-delta, -fn));
    eq.through(0) = contact ? side_ * fn : T(0.0);
  }

 private:
  double K_, s_stop_, side_, d_;
};

}  // namespace hydromech::mechanical
