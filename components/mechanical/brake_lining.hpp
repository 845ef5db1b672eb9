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
  enum { kA, kB, kF };
  enum { kContact };
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.BrakeLining",
      .doc = "Brake lining (3.142): F = wl hl sigma(eps), sigma = 0 for eps <= 0 (the gap opens, no tension), else "
             "E0 eps + (Emax - E0)(eps - tau (1 - exp(-eps/tau))); tangent modulus E0 + (Emax - E0)(1 - exp(-eps/tau)) "
             "(3.143). Strain eps = eps_pre + (s_a - s_b)/tl, tau on the same fractional scale (erratum 5). a on the "
             "-s side (shoe), b on the +s side (disc); through(a) = F, through(b) = -F; output F = the clamping force. "
             "Preload: eps_pre (negative: an initial gap of -eps_pre tl), or F_pre solved for wl hl sigma(eps_pre) = "
             "F_pre.",
      .ports = {{"a", core::Domain::kTranslational, "shoe side (-s), pushed towards -s"},
                {"b", core::Domain::kTranslational, "disc side (+s), pushed towards +s"},
                {"F", core::Domain::kSignalOut, "lining (clamping) force [N]"}},
      .params = {{"E0", "Pa", "initial modulus", 0.01e9, 0.0},
                 {"Emax", "Pa", "modulus at large strain", 0.15e9, 0.0},
                 {"tau", "1", "strain scale of the progressive region", 0.08, 0.0},
                 {"wl", "m", "lining width", 0.300, 0.0},
                 {"hl", "m", "lining height", 0.2025, 0.0},
                 {"tl", "m", "lining thickness", 0.025, 0.0},
                 {"eps_pre", "1", "strain at zero flange displacement (default 0)", core::kRequired, -core::kInf,
                  core::kInf, core::ParamKind::kReal, "", true},
                 {"F_pre", "N", "force at zero flange displacement (instead of eps_pre)", core::kRequired, 0.0,
                  core::kInf, core::ParamKind::kReal, "", true}},
      .modes = {{"contact", "1 while the lining is compressed (eps > 0)"}}};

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
  void Start(double* y, double*) const override { y[kF] = Force(0.0); }

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T eps = eps_pre_ + (x.across(kA) - x.across(kB)) / tl_;
    const bool contact = x.Switch(kContact, eps);
    if (x.guards_only()) return;
    const T f = contact ? area_ * CompressedStress(eps) : T(0.0);
    eq.through(kA) = f;
    eq.through(kB) = -f;
    eq.output(kF) = x.in(kF) - f;
  }

 private:
  double E0_, Emax_, tau_, tl_, area_;
  double eps_pre_;
};

}  // namespace hydromech::mechanical
