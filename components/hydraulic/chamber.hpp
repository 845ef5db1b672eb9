#pragma once
#include "components/hydraulic/piston_laws.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Variable-volume piston chamber: a Piston whose oil is compressible (continuity 3.107):
///   V = V_dead + direction A (s - s0)
///   q_a = V / beta_e(p) dp/dt + dV/dt,  dV/dt = direction A ds/dt
///   force on the flange direction A p (through(flange) = -direction A p)
/// s0 is the flange position where V = V_dead. In the capacitance term V is floored
/// at 1e-3 V_dead, so a bottomed-out piston keeps a finite, positive capacitance.
/// With V_dead = 0 the floor is 0 and the chamber adds no capacitance past the
/// bottom; then a Volume must share the port. That is the brake stand of the reduced
/// model (3.167): Volume V0 + Chamber(V_dead = 0, direction = -1, count 2N) gives
///   dp/dt = beta_e(p)/(V0 - 2N A x) (Q + 2N A dx/dt)  for x <= 0.
class Chamber final : public core::Component<Chamber> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "pressure port"};
  static constexpr core::TranslationalPort kFlange{1, "flange", "piston rod"};
  static inline const core::RealParam kArea = piston::kArea;
  static inline const core::IntParam kDirection = piston::kDirection;
  static inline const core::RealParam kVDead =
      core::Real("V_dead", "m^3", "oil volume at s = s0").Default(0.0).NonNegative();
  static inline const core::RealParam kS0 = core::Real("s0", "m", "flange position where V = V_dead").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Chamber",
      .doc = "Piston chamber (3.107): V = V_dead + direction A (s - s0), q = V/beta_e(p) dp/dt + dV/dt with "
             "dV/dt = direction A ds/dt, force direction A p on the flange (through(flange) = -direction A p; "
             "direction -1: pressure pushes towards -s). V is floored at 1e-3 V_dead in V/beta_e (finite, "
             "positive capacitance when bottomed out; no floor for V_dead = 0: then connect a Volume to the port). "
             "Volume V0 + Chamber(V_dead = 0, count 2N) is the stand of (3.167): "
             "dp/dt = beta_e/(V0 - 2N A x) (Q + 2N A dx/dt).",
      .ports = {kA, kFlange},
      .params = {kArea, kDirection, kVDead, kS0},
      .uses_fluid = true};

  explicit Chamber(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    piston::Displacement(signed_area_, kA, kFlange, x, eq);
    const T V = Max(V_dead_ + signed_area_ * (x.s(kFlange) - s0_), T(V_floor_));
    eq.flow(kA) += V / fluid_->EffectiveBulkModulus(x.p(kA)) * x.p_dot(kA);
  }

 private:
  double signed_area_, V_dead_, s0_, V_floor_;
  std::shared_ptr<const core::Fluid> fluid_;
};

}  // namespace hydromech::hydraulic
