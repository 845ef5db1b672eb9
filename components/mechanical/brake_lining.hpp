#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Brake lining pressed between the shoe and the disc (thesis 3.142, 3.143):
///   sigma(eps) = 0 for eps <= 0, else E0 eps + (Emax - E0)(eps - tau (1 - exp(-eps/tau)))
///   F = wl hl sigma(eps),  eps = eps_pre + (s_a - s_b)/tl,  tangent modulus E0 + (Emax-E0)(1 - exp(-eps/tau))
/// Flange a on the -s side (the shoe), b on the +s side (the disc); the lining pushes
/// them apart (through(a) = F, through(b) = -F). In tension the gap opens: F = 0.
/// tau is on the same fractional strain scale as eps (erratum 5). The signal output F
/// is the lining force, i.e. the clamping force F_C of a caliper half.
/// Event: mode `contact` while eps > 0; inside a step the compressed branch is held (and
/// continued smoothly a little beyond eps = 0) so the kink of sigma at eps = 0 (slope 0
/// -> E0) falls on an event, not inside a step.
class BrakeLining final : public core::Component<BrakeLining> {
 public:
  static constexpr core::TranslationalPort kA{0, "a", "shoe side (-s), pushed towards -s"};
  static constexpr core::TranslationalPort kB{1, "b", "disc side (+s), pushed towards +s"};
  static constexpr core::SignalOut kF{2, "F", "lining (clamping) force [N]"};
  static constexpr core::ModeId kContact{0, "contact", "1 while the lining is compressed (eps > 0)"};
  static inline const core::RealParam kE0 = core::Real("E0", "Pa", "initial modulus").Default(0.01e9).NonNegative();
  static inline const core::RealParam kEmax =
      core::Real("Emax", "Pa", "modulus at large strain").Default(0.15e9).Positive();
  static inline const core::RealParam kTau =
      core::Real("tau", "1", "strain scale of the progressive region").Default(0.08).Positive();
  static inline const core::RealParam kWl = core::Real("wl", "m", "lining width").Default(0.300).Positive();
  static inline const core::RealParam kHl = core::Real("hl", "m", "lining height").Default(0.2025).Positive();
  static inline const core::RealParam kTl = core::Real("tl", "m", "lining thickness").Default(0.025).Positive();
  static inline const core::RealParam kEpsPre =
      core::Real("eps_pre", "1", "strain at zero flange displacement (default 0)").Optional();
  static inline const core::RealParam kFPre =
      core::Real("F_pre", "N", "force at zero flange displacement (instead of eps_pre)").NonNegative().Optional();
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.BrakeLining",
      .doc = "Brake lining (3.142): F = wl hl sigma(eps), sigma = 0 for eps <= 0 (the gap opens, no tension), else "
             "E0 eps + (Emax - E0)(eps - tau (1 - exp(-eps/tau))); tangent modulus E0 + (Emax - E0)(1 - exp(-eps/tau)) "
             "(3.143). Strain eps = eps_pre + (s_a - s_b)/tl, tau on the same fractional scale (erratum 5). a on the "
             "-s side (shoe), b on the +s side (disc); through(a) = F, through(b) = -F; output F = the clamping force. "
             "Preload: eps_pre (negative: an initial gap of -eps_pre tl), or F_pre solved for wl hl sigma(eps_pre) = "
             "F_pre.",
      .ports = {kA, kB, kF},
      .params = {kE0, kEmax, kTau, kWl, kHl, kTl, kEpsPre, kFPre},
      .modes = {kContact},
      .alternatives = {core::OneOf({{"eps_pre"}, {"F_pre"}}).Optional()}};

  explicit BrakeLining(const core::Parameters& p);

  /// Stress at strain eps (3.142).
  template <typename T>
  T Stress(const T& eps) const {
    if (eps <= 0.0) return T(0.0);
    return CompressedStress(eps);
  }
  /// The compressed branch of 3.142, continued to eps <= 0.
  template <typename T>
  T CompressedStress(const T& eps) const {
    return E0_ * eps + (Emax_ - E0_) * (eps - tau_ * (1.0 - exp(-eps / tau_)));
  }
  /// Force at flange compression c = s_a - s_b.
  template <typename T>
  T Force(const T& compression) const {
    return area_ * Stress(eps_pre_ + compression / tl_);
  }
  double preload() const { return eps_pre_; }  // eps_pre [1]
  /// The output starts at the preload force: a steady-state Newton start that knows the force scale.
  void Start(core::StartValues& s) const override { s.out(kF) = Force(0.0); }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T eps = eps_pre_ + (x.s(kA) - x.s(kB)) / tl_;
    const bool contact = x.Switch(kContact, eps);
    if (x.guards_only()) return;
    const T f = contact ? area_ * CompressedStress(eps) : T(0.0);
    eq.force(kA) = f;
    eq.force(kB) = -f;
    eq.output(kF) = x.out(kF) - f;
  }

 private:
  double E0_, Emax_, tau_, tl_, area_;
  double eps_pre_;
};

}  // namespace hydromech::mechanical
