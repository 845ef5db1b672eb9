#pragma once
// Helpers of the signal blocks. Piecewise signals described by increasing corner
// times c(0) < c(1) < ...: the segment containing t, consistent with the solver's
// breakpoints and left limits, and the corners in a time window (declared as
// breakpoints). Output magnitudes for the tolerances (OutputNominal).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/component.hpp"

namespace hydromech::signal {

/// The index j with c(j) <= t < c(j+1), or -1 before c(0). At t == c(j) with `left`
/// (the solver approaching the breakpoint from the left) t belongs to segment j-1.
/// `guess` is any nearby index (from floor arithmetic); the corner function itself
/// decides, so values and breakpoints agree to the last bit.
template <typename Corner>
long SegmentAt(double t, bool left, long guess, const Corner& c) {
  const auto before = [&](double tb) { return t < tb || (t == tb && left); };
  if (before(c(0))) return -1;
  long j = guess < 0 ? 0 : guess;
  while (j > 0 && before(c(j))) --j;
  while (!before(c(j + 1))) ++j;
  return j;
}

/// Appends the corners c(j) in [t0, t1], starting the search at index `first` (<= the first one).
template <typename Corner>
void AppendCorners(double t0, double t1, long first, const Corner& c, std::vector<double>& out) {
  for (long j = first < 0 ? 0 : first; c(j) <= t1; ++j) {
    if (c(j) >= t0) out.push_back(c(j));
  }
}

/// Number of whole periods T from start to t (for guesses), clamped at 0.
inline long PeriodsSince(double t, double start, double period) {
  const double n = std::floor((t - start) / period);
  return n > 0.0 ? static_cast<long>(n) : 0;
}

/// Magnitude of a signal oscillating by `amplitude` about `offset`, for its tolerance
/// (ComponentBase::OutputNominal): |offset| + |amplitude|, 1 when both are zero.
inline double PeakNominal(double offset, double amplitude) {
  const double m = std::abs(offset) + std::abs(amplitude);
  return m > 0.0 ? m : 1.0;
}

/// Magnitude of a signal limited to [lo, hi]: the larger finite, non-zero |limit|; NaN
/// (the network's default) when neither is.
inline double LimitNominal(double lo, double hi) {
  double m = 0.0;
  for (double v : {lo, hi}) {
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  }
  return m > 0.0 ? m : std::nan("");
}

/// Base of the periodic sources with corners (signal.Square, signal.Triangle): the
/// parameters amplitude, frequency, offset, t_start (Derived declares their handles
/// kAmplitude, kFrequency (> 0), kOffset, kTStart and the output kY); the output
/// y = Value(t, left) of the derived class; y = offset before t_start (start value); every
/// corner is a breakpoint. Derived supplies Corner(j) (increasing, Corner(0) = t_start),
/// Guess(t) (a nearby corner index) and Value.
template <typename Derived>
class PeriodicSource : public core::Component<Derived> {
 public:
  explicit PeriodicSource(const core::Parameters& p)
      : core::Component<Derived>(p),
        amplitude_(p.Get(Derived::kAmplitude)),
        period_(1.0 / p.Get(Derived::kFrequency)),
        offset_(p.Get(Derived::kOffset)),
        t_start_(p.Get(Derived::kTStart)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(Derived::kY) = x.out(Derived::kY) - self().Value(x.time(), x.left_limit());
  }
  void Start(core::StartValues& s) const final { s.out(Derived::kY) = offset_; }
  double OutputNominal(int) const final { return PeakNominal(offset_, amplitude_); }
  void Breakpoints(double t0, double t1, std::vector<double>& out) const final {
    AppendCorners(t0, t1, self().Guess(t0) - 2, [this](long j) { return self().Corner(j); }, out);
  }

 protected:
  /// The corner segment containing t (SegmentAt), -1 before t_start.
  long Segment(double t, bool left) const {
    return SegmentAt(t, left, self().Guess(t), [this](long j) { return self().Corner(j); });
  }
  const Derived& self() const { return static_cast<const Derived&>(*this); }

  double amplitude_, period_, offset_, t_start_;
};

}  // namespace hydromech::signal
