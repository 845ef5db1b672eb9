#include "components/signal/table.hpp"

#include <algorithm>
#include <cmath>

namespace hydromech::signal {

Table::Table(const core::Parameters& p) : Component(p), hold_(p.Get(kInterpolation) == "hold") {
  const core::Table& pts = p.Get(kPoints);
  if (pts.empty()) p.Fail(kPoints, "needs at least one point [t, y]");
  for (size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].size() != 2) p.Fail(kPoints, "row " + std::to_string(i) + " must be [t, y]");
    if (i > 0 && !(pts[i][0] > pts[i - 1][0])) p.Fail(kPoints, "times must increase (row " + std::to_string(i) + ")");
    t_.push_back(pts[i][0]);
    y_.push_back(pts[i][1]);
  }
}

double Table::Value(double t, bool left) const {
  // Index of the last point at or before t (strictly before when taking the left limit).
  const auto it = left ? std::lower_bound(t_.begin(), t_.end(), t) : std::upper_bound(t_.begin(), t_.end(), t);
  if (it == t_.begin()) return y_.front();
  const size_t i = static_cast<size_t>(it - t_.begin()) - 1;
  if (hold_ || i + 1 >= t_.size()) return y_[i];
  const double w = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return y_[i] + w * (y_[i + 1] - y_[i]);
}

double Table::OutputNominal(int) const {
  double m = 0.0;
  for (double v : y_) m = std::max(m, std::abs(v));
  return m > 0.0 ? m : 1.0;
}

void Table::Breakpoints(double, double, std::vector<double>& out) const { out.insert(out.end(), t_.begin(), t_.end()); }

}  // namespace hydromech::signal
