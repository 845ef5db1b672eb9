#include "components/signal/square.hpp"

namespace hydromech::signal {

double Square::Corner(long j) const {
  const double periods = static_cast<double>(j / 2) + (j % 2 == 1 ? duty_ : 0.0);
  return t_start_ + periods * period_;
}

double Square::Value(double t, bool left) const {
  const long j = Segment(t, left);
  if (j < 0) return offset_;
  return j % 2 == 0 ? offset_ + amplitude_ : offset_ - amplitude_;
}

}  // namespace hydromech::signal
