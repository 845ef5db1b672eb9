#include "components/signal/ramp.hpp"

#include <algorithm>
#include <cmath>

namespace hydromech::signal {

Ramp::Ramp(const core::Parameters& p)
    : Component(p),
      height_(p.Real("height")),
      duration_(p.Real("duration")),
      offset_(p.Real("offset")),
      t_start_(p.Real("t_start")) {
  if (!(duration_ > 0.0)) p.Fail("duration", "must be positive (use signal.Step for a jump)");
}

double Ramp::Value(double t) const {
  if (t <= t_start_) return offset_;
  if (t >= t_start_ + duration_) return offset_ + height_;
  return offset_ + height_ * (t - t_start_) / duration_;
}

double Ramp::OutputNominal(int) const {
  const double m = std::max(std::abs(offset_), std::abs(offset_ + height_));
  return m > 0.0 ? m : 1.0;
}

}  // namespace hydromech::signal
