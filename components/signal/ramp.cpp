#include "components/signal/ramp.hpp"

#include <algorithm>
#include <cmath>

namespace hydromech::signal {

Ramp::Ramp(const core::Parameters& p)
    : Component(p),
      height_(p.Get(kHeight)),
      duration_(p.Get(kDuration)),
      offset_(p.Get(kOffset)),
      t_start_(p.Get(kTStart)) {}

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
