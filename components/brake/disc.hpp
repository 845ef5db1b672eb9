#pragma once
#include "core/component.hpp"

namespace hydromech::brake {

/// Brake disc of one caliper: the clamping force FC of a caliper half (the normal force
/// on each of the two disc surfaces, signal input, e.g. a BrakeLining's output F) gives
///   FB = 2 mu FC                (2.3)
///   TB = FB (DB - wl)/2         (2.4)
/// acting against the rotation of the flange (the drum or pulley):
///   torque on the flange = -TB tanh(w / w_eps),  w = dphi/dt  (through = TB tanh(w/w_eps)).
/// The tanh regularises the sign of the friction torque (a damper of rate TB/w_eps for
/// |w| << w_eps, so a held drum creeps instead of sticking). FC < 0 counts as 0.
/// "count": N on the instance gives N identical calipers.
class Disc final : public core::Component<Disc> {
 public:
  enum { kFlange, kFC };
  static inline const core::Declaration kDeclaration{
      .type = "brake.Disc",
      .doc = "Disc brake torque of one caliper: FB = 2 mu FC (2.3), TB = FB (DB - wl)/2 (2.4) against the rotation: "
             "torque on the flange -TB tanh(w/w_eps), w = dphi/dt (through = TB tanh(w/w_eps)). FC is the clamping "
             "force of one caliper half (signal input, e.g. mechanical.BrakeLining F; negative values count as 0). "
             "count N: N calipers.",
      .ports = {{"flange", core::Domain::kRotational, "drum or pulley carrying the disc"},
                {"FC", core::Domain::kSignalIn, "clamping force of a caliper half [N]"}},
      .params = {{"mu", "1", "lining-disc friction coefficient", core::kRequired, 0.0},
                 {"DB", "m", "brake disc diameter", core::kRequired, 0.0},
                 {"wl", "m", "lining width (table 4.3)", 0.300, 0.0},
                 {"w_eps", "rad/s", "regularisation speed of the friction sign", 1e-3, 0.0}}};

  explicit Disc(const core::Parameters& p);

  /// TB per unit clamping force: 2 mu (DB - wl)/2.
  double lever() const { return lever_; }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T torque = lever_ * Max(x.in(kFC), T(0.0));
    eq.through(kFlange) = torque * tanh(x.across_dot(kFlange) / w_eps_);
  }

 private:
  double lever_, w_eps_;
};

}  // namespace hydromech::brake
