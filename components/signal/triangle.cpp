#include "components/signal/triangle.hpp"

#include <cmath>

namespace hydromech::signal {

double Triangle::Corner(long j) const {
  return j == 0 ? t_start_ : t_start_ + static_cast<double>(2 * j - 1) * 0.25 * period_;
}

double Triangle::CornerValue(long j) const {
  if (j == 0) return 0.0;
  return j % 2 == 1 ? amplitude_ : -amplitude_;
}

long Triangle::Guess(double t) const {
  const double g = std::floor(2.0 * (t - t_start_) / period_ + 0.5);
  return g > 0.0 ? static_cast<long>(g) : 0;
}

double Triangle::Value(double t, bool left) const {
  const long j = Segment(t, left);
  if (j < 0) return offset_;
  const double c0 = Corner(j), c1 = Corner(j + 1);
  const double v0 = CornerValue(j), v1 = CornerValue(j + 1);
  return offset_ + v0 + (v1 - v0) * (t - c0) / (c1 - c0);
}

}  // namespace hydromech::signal
