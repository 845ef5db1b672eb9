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
  static constexpr core::TranslationalPort kA{0, "a", "flange a"};
  static constexpr core::TranslationalPort kB{1, "b", "flange b"};
  static constexpr core::ModeId kTension{0, "tension", "1 while the +r side of the play is closed"};
  static constexpr core::ModeId kCompression{1, "compression", "1 while the -r side of the play is closed"};
  static inline const core::RealParam kPlay =
      core::Real("play", "m", "total free play (both sides together)").NonNegative();
  static inline const core::RealParam kK = core::Real("K", "N/m", "contact stiffness").NonNegative();
  static inline const core::RealParam kD = core::Real("d", "N s/m", "contact damping").Default(0.0).NonNegative();
  static inline const core::RealParam kSRel0 =
      core::Real("s_rel0", "m", "relative position s_b - s_a at the centre of the play").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.Gap",
      .doc = "Backlash (gaps of fig. 3.34): r = s_b - s_a - s_rel0, h = play/2; f = max(0, K (r - h) + d dr/dt) for r > h, "
             "min(0, K (r + h) + d dr/dt) for r < -h, 0 inside the play; f > 0 in tension "
             "(through(a) = -f, through(b) = f). Damping only in contact, never sticking.",
      .ports = {kA, kB},
      .params = {kPlay, kK, kD, kSRel0},
      .modes = {kTension, kCompression}};

  explicit Gap(const core::Parameters& p)
      : Component(p), half_(0.5 * p.Get(kPlay)), K_(p.Get(kK)), d_(p.Get(kD)), s_rel0_(p.Get(kSRel0)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T r = x.s(kB) - x.s(kA) - s_rel0_;
    const T damping = d_ * (x.s_dot(kB) - x.s_dot(kA));
    const T f_t = K_ * (r - half_) + damping;  // tension-side contact force (> 0 in contact)
    const T f_c = K_ * (r + half_) + damping;  // compression side (< 0 in contact)
    T f(0.0);
    // Open while the play is not used up or the contact would pull (separating faster
    // than the spring pushes): closes where both turn.
    if (x.Switch(kTension, r > half_ && f_t > 0.0, f_t, Max(half_ - r, -f_t))) f = f + f_t;
    if (x.Switch(kCompression, r < -half_ && f_c < 0.0, -f_c, Max(r + half_, f_c))) f = f + f_c;
    eq.force(kA) = -f;
    eq.force(kB) = f;
  }

 private:
  double half_, K_, d_, s_rel0_;
};

}  // namespace hydromech::mechanical
