#include "components/hydraulic/relief_valve_dynamic.hpp"

#include <cmath>
#include <numbers>

namespace hydromech::hydraulic {

ReliefValveDynamic::ReliefValveDynamic(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      d_s_(p.Get(kDs)),
      a_s_(std::numbers::pi / 4.0 * d_s_ * d_s_),
      p_crack_(p.Get(kPCrack)),  // NaN when not given
      k_(p.Get(kK)),
      m_eq_(p.Get(kM) + p.Get(kMSpring) / 3.0),
      b_(0.0),
      x_max_(p.Get(kXMax)),
      k_c_(p.Get(kKc)),
      dx_(p.Get(kStopWidth) * p.Get(kXMax)),
      k_ff_(p.Get(kKff)),
      a_leak_(0.0),
      sin_a_(p.Given(kAlpha) ? std::sin(p.Get(kAlpha)) : 1.0),
      cos_a_(p.Given(kAlpha) ? std::cos(p.Get(kAlpha)) : 0.0),
      x0_(p.Get(kX0)),
      v0_(p.Get(kV0)),
      f_scale_(0.0),
      cone_(p.Given(kAlpha)) {
  if (!(m_eq_ > 0.0)) p.Fail(kM, "the moving mass m + m_spring/3 must be positive");
  if (cone_ && x_max_ * sin_a_ * cos_a_ >= d_s_) p.Fail(kXMax, "too long for the cone: the area would shrink");
  b_ = p.GetOr(kDamping, std::sqrt(k_ * m_eq_));
  a_leak_ = 0.0;
  const double a_open = Area(x_max_);
  a_leak_ = ReadLeakArea(p, kALeak, a_open);
  f_scale_ = k_ * x_max_;
}

void ReliefValveDynamic::CheckConnections() const {
  if (std::isnan(p_crack_) && !Connected(kSet)) FailParameter(kPCrack, "give p_crack, or connect the input 'p_set'");
}

void ReliefValveDynamic::Start(core::StartValues& s) const {
  s.var(kX) = x0_;
  s.var(kV) = v0_;
}

}  // namespace hydromech::hydraulic
