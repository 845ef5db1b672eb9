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
/// Events: modes `tension` (the r > h side) and `compression` (the r < -h side), each
/// closing where the play is used up and opening where its contact force changes sign.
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
                 {"s_rel0", "m", "relative position s_b - s_a at the centre of the play", 0.0}},
      .modes = {{"tension", "1 while the +r side of the play is closed"},
                {"compression", "1 while the -r side of the play is closed"}}};

  explicit Gap(const core::Parameters& p)
      : Component(p), half_(0.5 * p.Real("play")), K_(p.Real("K")), d_(p.Real("d")), s_rel0_(p.Real("s_rel0")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T r = x.across(1) - x.across(0) - s_rel0_;
    const T damping = d_ * (x.across_dot(1) - x.across_dot(0));
    const T f_t = K_ * (r - half_) + damping;  // tension-side contact force (> 0 in contact)
    const T f_c = K_ * (r + half_) + damping;  // compression side (< 0 in contact)
    T f(0.0);
    // Open while the play is not used up or the contact would pull (separating faster
    // than the spring pushes): closes where both turn.
    if (x.Switch(0, r > half_ && f_t > 0.0, f_t, Max(half_ - r, -f_t))) f = f + f_t;
    if (x.Switch(1, r < -half_ && f_c < 0.0, -f_c, Max(r + half_, f_c))) f = f + f_c;
    eq.through(0) = -f;
    eq.through(1) = f;
  }

 private:
  double half_, K_, d_, s_rel0_;
};

}  // namespace hydromech::mechanical
