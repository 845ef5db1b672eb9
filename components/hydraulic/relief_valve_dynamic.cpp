#include "components/hydraulic/relief_valve_dynamic.hpp"

#include <cmath>
#include <numbers>

namespace hydromech::hydraulic {

ReliefValveDynamic::ReliefValveDynamic(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      d_s_(p.Real("d_s")),
      a_s_(std::numbers::pi / 4.0 * d_s_ * d_s_),
      p_crack_(p.Given("p_crack") ? p.Real("p_crack") : std::nan("")),
      k_(p.Real("k")),
      m_eq_(p.Real("m") + p.Real("m_spring") / 3.0),
      b_(0.0),
      x_max_(p.Real("x_max")),
      k_c_(p.Real("K_c")),
      dx_(p.Real("stop_width") * p.Real("x_max")),
      k_ff_(p.Real("K_ff")),
      a_leak_(0.0),
      sin_a_(p.Given("alpha") ? std::sin(p.Real("alpha")) : 1.0),
      cos_a_(p.Given("alpha") ? std::cos(p.Real("alpha")) : 0.0),
      x0_(p.Real("x0")),
      v0_(p.Real("v0")),
      f_scale_(0.0),
      cone_(p.Given("alpha")),
      name_(p.instance()) {
  if (d_s_ <= 0.0) p.Fail("d_s", "must be positive");
  if (k_ <= 0.0) p.Fail("k", "must be positive");
  if (m_eq_ <= 0.0) p.Fail("m", "must be positive");
  if (x_max_ <= 0.0) p.Fail("x_max", "must be positive");
  if (cone_ && !(p.Real("alpha") > 0.0 && p.Real("alpha") < std::numbers::pi / 2.0)) {
    p.Fail("alpha", "the half-angle must lie in (0, 90 deg)");
  }
  if (cone_ && x_max_ * sin_a_ * cos_a_ >= d_s_) p.Fail("x_max", "too long for the cone: the area would shrink");
  b_ = p.Given("b") ? p.Real("b") : std::sqrt(k_ * m_eq_);
  if (b_ < 0.0) p.Fail("b", "must not be negative");
  a_leak_ = 0.0;
  const double a_open = Area(x_max_);
  a_leak_ = ReadLeakArea(p, a_open);
  f_scale_ = k_ * x_max_;
}

void ReliefValveDynamic::Start(double* y, double*) const {
  if (std::isnan(p_crack_) && !Connected(kSet)) {
    throw core::InputError(name_ + ": hydraulic.ReliefValveDynamic needs p_crack or a connected input p_set");
  }
  y[3] = x0_;
  y[4] = v0_;
}

}  // namespace hydromech::hydraulic
