#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Backlash between two flanges (the gaps b..g of the 5-mass caliper, fig. 3.34): free
/// play of total width `play` centred at the relative position r = s_b - s_a - s_rel0 = 0,
/// stiff contact (K, d) on either side; h = play/2.
/// Tension-positive force (the Spring convention: through(a) = -f, through(b) = f):
///   f = max(0, K (r - h) + d dr/dt)   for r > h
///   f = min(0, K (r + h) + d dr/dt)   for r < -h
///   f = 0                                otherwise
/// The damping acts only in contact and never makes the contact pull (tension on the
/// compressive side or vice versa).
class Gap final : public core::Component<Gap> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Gap",
      .doc = "Backlash (gaps of fig. 3.34): r = s_b - s_a - s_rel0, h = play/2; f = max(0, K (r - h) + d dr/dt) for r > h, "
             "min(0, K (r + h) + d dr/dt) for r < -h, 0 inside the play; f > 0 in tension "
             "(through(a) = -f, through(b) = f). Damping only in contact, never sticking.",
      .ports = {{"a", core::Domain::kTranslational, "flange a"}, {"b", core::Domain::kTranslational, "flange b"}},
      .params = {{"play", "m", "total free play (both sides together)", core::kRequired, 0.0},
                 {"K", "N/m", "contact stiffness", core::kRequired, 0.0},
                 {"d", "N s/m", "contact damping", 0.0, 0.0},
                 {"s_rel0", "m", "relative position s_b - s_a at the centre of the play", 0.0}}};

  explicit Gap(const core::Parameters& p)
      : Component(p), half_(0.5 * p.Real("play")), K_(p.Real("K")), d_(p.Real("d")), s_rel0_(p.Real("s_rel0")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T r = x.across(1) - x.across(0) - s_rel0_;
    const T damping = d_ * (x.across_dot(1) - x.across_dot(0));
    T f(0.0);
    if (r > half_) f = Max(K_ * (r - half_) + damping, T(0.0));
    if (r < -half_) f = Min(K_ * (r + half_) + damping, T(0.0));
    eq.through(0) = -f;
    eq.through(1) = f;
  }

 private:
  double half_, K_, d_, s_rel0_;
};

}  // namespace hydromech::mechanical
