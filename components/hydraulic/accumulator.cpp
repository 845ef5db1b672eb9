#include "components/hydraulic/accumulator.hpp"

#include <algorithm>
#include <cmath>

namespace hydromech::hydraulic {

Accumulator::Accumulator(const core::Parameters& p)
    : Component(p),
      v_t_(p.Get(kV0)),
      p_pre_(p.Get(kPPre)),
      p_pre_abs_(p.Get(kPPre) + p.Get(kPAtm)),
      n_(p.Get(kN)),
      v_dead_(p.GetOr(kVDead, 0.05 * p.Get(kV0))),
      v_c_(0.0),
      k_s_(0.0),
      dv_(0.0),
      g_in_(p.GetOr(kGIn, 0.0)),
      tau_th_(p.GetOr(kTauTh, 0.0)),
      p_atm_(p.Get(kPAtm)),
      p0_(p.Get(kP0)),  // NaN when not given
      thermal_(p.Given(kTauTh)) {
  if (!(v_dead_ < v_t_)) p.Fail(kVDead, "must be below V0");
  v_c_ = v_t_ - v_dead_;
  dv_ = p.Get(kStopWidth) * v_c_;
  const double p_full_abs = p_pre_abs_ * std::pow(v_t_ / v_dead_, n_);
  k_s_ = p.GetOr(kKs, 1e3 * p_full_abs / v_c_);
  if (thermal_) phi_ = AddVariable(kPhi);
}

double Accumulator::VolumeAt(double p, double phi) const {
  // p_L is increasing in V_L: bracket below the empty stop and just short of the gas floor.
  double lo = -1.0, hi = v_t_ - 0.5 * v_dead_;
  while (LiquidPressure(lo, phi) > p && lo > -1e6) lo *= 2.0;
  if (LiquidPressure(hi, phi) < p) return hi;
  for (int i = 0; i < 300; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (LiquidPressure(mid, phi) < p) {
      lo = mid;
    } else {
      hi = mid;
    }
    if (hi - lo < 1e-15 * v_t_) break;
  }
  return 0.5 * (lo + hi);
}

void Accumulator::Start(core::StartValues& s) const {
  if (std::isnan(p0_)) {
    if (thermal_) s.var(phi_) = 1.0;
    return;
  }
  s.p(kA) = p0_;  // with G_in p0 is the liquid's pressure; the port's start value is then only a guess
  if (!thermal_) {
    s.var(kV) = VolumeAt(p0_);
    return;
  }
  // At rest the gas has the wall temperature (theta = 1): the isothermal volume, phi = (V_G/V_T)^(n-1).
  const double v_g = std::min(v_t_, p_pre_abs_ * v_t_ / (p0_ + p_atm_));
  const double phi = std::pow(v_g / v_t_, n_ - 1.0);
  s.var(kV) = VolumeAt(p0_, phi);
  s.var(phi_) = phi;
}

}  // namespace hydromech::hydraulic
