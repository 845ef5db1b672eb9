#pragma once
#include "components/signal/periodic.hpp"

namespace hydromech::signal {

/// Triangle wave about `offset`, in phase with signal.Sine of the same frequency and
/// start: y = offset before t_start, then rising with slope 4 amplitude / T to the peak
/// offset + amplitude at t_start + T/4, falling to offset - amplitude at t_start + 3T/4,
/// and so on (T = 1/frequency). The corners t_start and t_start + (2j - 1) T/4 are breakpoints.
class Triangle final : public PeriodicSource<Triangle> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "signal.Triangle",
      .doc = "Triangle wave in phase with a sine: offset before t_start, then offset + amplitude at "
             "t_start + T/4, offset - amplitude at t_start + 3T/4, ... (T = 1/frequency); corners are breakpoints.",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"amplitude", "", "peak value above offset", 1.0},
                 {"frequency", "Hz", "frequency", core::kRequired, 0.0},
                 {"offset", "", "mean level, and the value before t_start", 0.0},
                 {"t_start", "s", "start time", 0.0}}};

  explicit Triangle(const core::Parameters& p) : PeriodicSource(p) {}

  /// Corner 0 is t_start, corner j >= 1 is t_start + (2j - 1) T/4 (a peak for odd j, a trough for even j).
  double Corner(long j) const;
  long Guess(double t) const;
  double Value(double t, bool left) const;

 private:
  double CornerValue(long j) const;  // relative to offset
};

}  // namespace hydromech::signal
