#pragma once
#include <cmath>

#include "core/component.hpp"

namespace hydromech::hoist {

/// Elastic head ropes, n in parallel, hanging from `top` (the pulley's rim flange or a
/// fixed point) to `bottom` (the conveyance); +s = down:
///   u = L0 + s_top                 unstretched hanging length (paying out lengthens it)
///   e = s_bottom - s_top           stretch
///   k = n EA / u                   the stiffness follows the hanging length
///   c = 2 zeta sqrt(k M)           (M: the hanging mass, for the damping only), or c given
///   T = k e + c (v_bottom - v_top) while taut (mode taut: e > 0), T = 0 slack: a rope
///                                  cannot push (the damping may pull it below 0 just
///                                  before the event at e = 0)
///   W = n m g u                    the rope's own weight, carried at the top flange
///   m_end = n m L0 / 2             the rope's mass, lumped half at each end (constant);
///                                  lump "bottom": the top half is not the rope's (m_top = 0)
///   v_top = ds_top/dt, v_bottom = ds_bottom/dt
///   through(top) = m_top dv_top/dt - T - W,  through(bottom) = m_end dv_bottom/dt + T
/// On a pulley, give lump "bottom" and add the top half to the pulley's J as r^2 n m L0 / 2:
/// the upper end moves with the rim, and a mass of its own there would make the DAE
/// index 2 (IDA's consistent initialisation fails on it).
/// Approximations: the tension is uniform (the stretch from the rope's own weight, n m g
/// u^2 / (2 n EA), is left out), and the end masses stay at the reference length L0
/// while the weight follows u.
class Rope final : public core::Component<Rope> {
 public:
  static constexpr core::TranslationalPort kTop{0, "top", "upper end (pulley rim flange)"};
  static constexpr core::TranslationalPort kBottom{1, "bottom", "lower end (the conveyance)"};
  static constexpr core::SignalOut kTOut{2, "T", "tension at the bottom, all n ropes [N]"};
  static constexpr core::Var kVTop{0, "v_top", "m/s", "velocity of the upper end", 1.0};
  static constexpr core::Var kVBottom{1, "v_bottom", "m/s", "velocity of the lower end", 1.0};
  static constexpr core::ModeId kTaut{0, "taut", "1 while the stretch e > 0"};
  static inline const core::IntParam kN = core::Integer("n", "ropes in parallel").Default(1).AtLeast(1).AtMost(100);
  static inline const core::RealParam kEA = core::Real("EA", "N", "axial stiffness of one rope").Positive();
  static inline const core::RealParam kM = core::Real("m", "kg/m", "mass per length of one rope").Positive();
  static inline const core::RealParam kL0 =
      core::Real("L0", "m", "unstretched hanging length at s_top = 0").Positive();
  static inline const core::RealParam kZeta =
      core::Real("zeta", "1", "damping ratio (with M)").Default(0.02).NonNegative();
  static inline const core::RealParam kMHang =
      core::Real("M", "kg", "hanging mass for the damping c = 2 zeta sqrt(k M)").Positive().Optional();
  static inline const core::RealParam kC =
      core::Real("c", "N s/m", "damping of all n ropes (alternative to M)").NonNegative().Optional();
  static inline const core::RealParam kG = core::Real("g", "m/s^2", "gravity").Default(9.81).NonNegative();
  static inline const core::RealParam kV0 =
      core::Real("v0", "m/s", "start velocity of both ends (init given)").Default(0.0);
  static inline const core::TextParam kLump =
      core::Text("lump", "the rope's mass: half at each end, or only the bottom half (top on a pulley)")
          .Default("ends")
          .OneOf({"ends", "bottom"});
  static inline const core::Declaration kDeclaration{
      .type = "hoist.Rope",
      .doc = "Elastic head ropes (n in parallel), +s down: u = L0 + s_top, e = s_bottom - s_top, "
             "T = n EA e / u + c de/dt while taut (e > 0, event), 0 slack; c = 2 zeta sqrt(k M) or given; "
             "the weight n m g u pulls the top down; the mass n m L0 lumped half at each end (lump \"bottom\": the top half belongs to the pulley's J).",
      .ports = {kTop, kBottom, kTOut},
      .params = {kN, kEA, kM, kL0, kZeta, kMHang, kC, kG, kV0, kLump},
      .vars = {kVTop, kVBottom},
      .modes = {kTaut},
      .alternatives = {core::OneOf({{"M"}, {"c"}})}};

  explicit Rope(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T u = L0_ + x.s(kTop);
    const T e = x.s(kBottom) - x.s(kTop);
    const bool taut = x.Switch(kTaut, e);
    if (x.guards_only()) return;
    const T tension = taut ? Tension(u, e, x.var(kVBottom) - x.var(kVTop)) : T(0.0);
    eq.internal(kVTop) = x.var(kVTop) - x.s_dot(kTop);
    eq.internal(kVBottom) = x.var(kVBottom) - x.s_dot(kBottom);
    eq.force(kTop) = m_top_ * x.var_dot(kVTop) - tension - weight_per_length_ * u;
    eq.force(kBottom) = m_end_ * x.var_dot(kVBottom) + tension;
    eq.output(kTOut) = x.out(kTOut) - tension;
  }
  void Start(core::StartValues& s) const override;
  void DeclarePattern(core::Pattern& p) const override;
  double OutputNominal(int) const override { return 1e5; }

  /// n EA / u: the stiffness at the hanging length u.
  double Stiffness(double u) const { return nEA_ / u; }

 private:
  /// k e + c de/dt with k = n EA / u and c given or 2 zeta sqrt(k M).
  template <typename T>
  T Tension(const T& u, const T& e, const T& e_dot) const {
    const T k = nEA_ / u;
    const T c = c_given_ ? T(c_) : 2.0 * zeta_ * sqrt(k * M_);
    return k * e + c * e_dot;
  }

  double nEA_, L0_, m_end_, m_top_, weight_per_length_, zeta_, M_, c_, v0_;
  bool c_given_;
};

}  // namespace hydromech::hoist
