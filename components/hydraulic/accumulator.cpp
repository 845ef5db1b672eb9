#include "components/hydraulic/accumulator.hpp"

#include <cmath>

namespace hydromech::hydraulic {

namespace {
double Optional(const core::Parameters& p, const char* name, double fallback) {
  return p.Given(name) ? p.Real(name) : fallback;
}
}  // namespace

Accumulator::Accumulator(const core::Parameters& p)
    : Component(p),
      v_t_(p.Real("V0")),
      p_pre_(p.Real("p_pre")),
      p_pre_abs_(p.Real("p_pre") + p.Real("p_atm")),
      n_(p.Real("n")),
      v_dead_(Optional(p, "V_dead", 0.05 * p.Real("V0"))),
      v_c_(0.0),
      k_s_(0.0),
      dv_(0.0),
      g_in_(Optional(p, "G_in", 0.0)),
      tau_th_(Optional(p, "tau_th", 0.0)),
      p_atm_(p.Real("p_atm")),
      p0_(Optional(p, "p0", std::nan(""))),
      thermal_(p.Given("tau_th")) {
  if (v_t_ <= 0.0) p.Fail("V0", "must be positive");
  if (!(v_dead_ > 0.0 && v_dead_ < v_t_)) p.Fail("V_dead", "must lie strictly between 0 and V0");
  if (p.Given("G_in") && g_in_ <= 0.0) p.Fail("G_in", "must be positive (leave it unset for no inlet resistance)");
  if (thermal_ && tau_th_ <= 0.0) p.Fail("tau_th", "must be positive (leave it unset for the polytropic law)");
  v_c_ = v_t_ - v_dead_;
  dv_ = p.Real("stop_width") * v_c_;
  const double p_full_abs = p_pre_abs_ * std::pow(v_t_ / v_dead_, n_);
  k_s_ = Optional(p, "K_s", 1e3 * p_full_abs / v_c_);
  if (k_s_ <= 0.0) p.Fail("K_s", "must be positive");
  if (thermal_) AddVariable({"phi", "1", "adiabat variable theta (V_G/V_T)^(n-1), theta = T_gas/T_wall", 1.0});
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

void Accumulator::Start(double* y, double* yp) const {
  (void)yp;
  if (std::isnan(p0_)) {
    if (thermal_) y[2] = 1.0;
    return;
  }
  y[kA] = p0_;  // with G_in p0 is the liquid's pressure; the port's start value is then only a guess
  if (!thermal_) {
    y[1] = VolumeAt(p0_);
    return;
  }
  // At rest the gas has the wall temperature (theta = 1): the isothermal volume, phi = (V_G/V_T)^(n-1).
  const double v_g = std::min(v_t_, p_pre_abs_ * v_t_ / (p0_ + p_atm_));
  const double phi = std::pow(v_g / v_t_, n_ - 1.0);
  y[1] = VolumeAt(p0_, phi);
  y[2] = phi;
}

}  // namespace hydromech::hydraulic
