#pragma once
#include "components/signal/periodic.hpp"

namespace hydromech::signal {

/// Square wave about `offset`: from t_start on, y = offset + amplitude for the first
/// duty * T of every period T = 1/frequency and offset - amplitude for the rest; y = offset
/// before t_start. Every jump (t_start + i T, t_start + (i + duty) T) is a breakpoint, and at
/// a jump the left limit gives the value before it. With duty 0.5 it is the sign of the
/// signal.Sine of the same frequency and start (phase 0).
class Square final : public PeriodicSource<Square> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kAmplitude =
      core::Real("amplitude", "", "half the peak-to-peak height").Default(1.0);
  static inline const core::RealParam kFrequency = core::Real("frequency", "Hz", "frequency").Positive();
  static inline const core::RealParam kDuty =
      core::Real("duty", "1", "fraction of the period at offset + amplitude").Default(0.5).Above(0.0).Below(1.0);
  static inline const core::RealParam kOffset =
      core::Real("offset", "", "mean level for duty 0.5, and the value before t_start").Default(0.0);
  static inline const core::RealParam kTStart = core::Real("t_start", "s", "start time (a rising edge)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Square",
      .doc = "Square wave: offset + amplitude for duty*T of each period T = 1/frequency from t_start, "
             "offset - amplitude for the rest, offset before t_start; every jump is a breakpoint.",
      .ports = {kY},
      .params = {kAmplitude, kFrequency, kDuty, kOffset, kTStart}};

  explicit Square(const core::Parameters& p) : PeriodicSource(p), duty_(p.Get(kDuty)) {}

  /// Jump j: t_start + (j/2) T for even j (rising), t_start + (j/2 + duty) T for odd j (falling).
  double Corner(long j) const;
  long Guess(double t) const { return 2 * PeriodsSince(t, t_start_, period_); }
  double Value(double t, bool left) const;

 private:
  double duty_;
};

}  // namespace hydromech::signal
