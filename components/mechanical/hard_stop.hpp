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
  static constexpr core::TranslationalPort kFlange{0, "flange", "the stopped flange"};
  static constexpr core::ModeId kContact{0, "contact", "1 while the flange presses on the stop"};
  static inline const core::RealParam kK = core::Real("K", "N/m", "contact stiffness").NonNegative();
  static inline const core::RealParam kSStop = core::Real("s_stop", "m", "position of the stop").Default(0.0);
  // -1 or +1: the range says [-1, 1], the constructor rejects the values between.
  static inline const core::RealParam kSide =
      core::Real("side", "1", "-1: blocks motion towards -s (stop below), +1: towards +s")
          .Default(-1.0)
          .AtLeast(-1.0)
          .AtMost(1.0);
  static inline const core::RealParam kD = core::Real("d", "N s/m", "contact damping").Default(0.0).NonNegative();
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.HardStop",
      .doc = "One-sided stop at s_stop blocking motion towards side (-1: -s, +1: +s): penetration "
             "delta = side (s - s_stop), force Fn = max(0, K delta + d ddelta/dt) for delta > 0 (else 0) pushing the "
             "flange away from the stop (through = side Fn); damping only in contact, never pulling. The caliper's "
             "rear stop max(0, -K (x + L)) (3.144) is side = -1, s_stop = -L.",
      .ports = {kFlange},
      .params = {kK, kSStop, kSide, kD},
      .modes = {kContact}};

  explicit HardStop(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T delta = side_ * (x.s(kFlange) - s_stop_);
    const T fn = K_ * delta + d_ * side_ * x.s_dot(kFlange);
    const bool contact = x.Switch(kContact, delta > 0.0 && fn > 0.0, fn, Max(-delta, -fn));
    eq.force(kFlange) = contact ? side_ * fn : T(0.0);
  }

 private:
  double K_, s_stop_, side_, d_;
};

}  // namespace hydromech::mechanical
