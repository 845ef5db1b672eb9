#pragma once
#include "components/signal/periodic.hpp"

namespace hydromech::signal {

/// Triangle wave about `offset`, in phase with signal.Sine of the same frequency and
/// start: y = offset before t_start, then rising with slope 4 amplitude / T to the peak
/// offset + amplitude at t_start + T/4, falling to offset - amplitude at t_start + 3T/4,
/// and so on (T = 1/frequency). The corners t_start and t_start + (2j - 1) T/4 are breakpoints.
class Triangle final : public PeriodicSource<Triangle> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kAmplitude = core::Real("amplitude", "", "peak value above offset").Default(1.0);
  static inline const core::RealParam kFrequency = core::Real("frequency", "Hz", "frequency").Positive();
  static inline const core::RealParam kOffset =
      core::Real("offset", "", "mean level, and the value before t_start").Default(0.0);
  static inline const core::RealParam kTStart = core::Real("t_start", "s", "start time").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Triangle",
      .doc = "Triangle wave in phase with a sine: offset before t_start, then offset + amplitude at "
             "t_start + T/4, offset - amplitude at t_start + 3T/4, ... (T = 1/frequency); corners are breakpoints.",
      .ports = {kY},
      .params = {kAmplitude, kFrequency, kOffset, kTStart}};

  explicit Triangle(const core::Parameters& p) : PeriodicSource(p) {}

  /// Corner 0 is t_start, corner j >= 1 is t_start + (2j - 1) T/4 (a peak for odd j, a trough for even j).
  double Corner(long j) const;
  long Guess(double t) const;
  double Value(double t, bool left) const;

 private:
  double CornerValue(long j) const;  // relative to offset
};

}  // namespace hydromech::signal
