#pragma once
#include <cmath>
#include <numbers>

#include "components/signal/periodic.hpp"
#include "core/component.hpp"

namespace hydromech::signal {

/// Sine y = offset + amplitude sin(2 pi f (t - t_start) + phase) from t_start on,
/// y = offset before (as Modelica.Blocks.Sources.Sine). t_start is a breakpoint (the
/// value jumps there unless the phase is 0 or pi).
class Sine final : public core::Component<Sine> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kAmplitude = core::Real("amplitude", "", "amplitude").Default(1.0);
  static inline const core::RealParam kFrequency = core::Real("frequency", "Hz", "frequency").NonNegative();
  static inline const core::RealParam kPhase = core::Real("phase", "rad", "phase at t_start").Default(0.0);
  static inline const core::RealParam kOffset =
      core::Real("offset", "", "value added to the sine (and the value before t_start)").Default(0.0);
  static inline const core::RealParam kTStart = core::Real("t_start", "s", "start time").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Sine",
      .doc = "Sine: y = offset + amplitude sin(2 pi frequency (t - t_start) + phase) from t_start "
             "(a breakpoint) on, offset before.",
      .ports = {kY},
      .params = {kAmplitude, kFrequency, kPhase, kOffset, kTStart}};

  explicit Sine(const core::Parameters& p)
      : Component(p),
        amplitude_(p.Get(kAmplitude)),
        omega_(2.0 * std::numbers::pi * p.Get(kFrequency)),
        phase_(p.Get(kPhase)),
        offset_(p.Get(kOffset)),
        t_start_(p.Get(kTStart)) {}

  double Value(double t, bool left) const {
    const bool before = t < t_start_ || (t == t_start_ && left);
    return before ? offset_ : offset_ + amplitude_ * std::sin(omega_ * (t - t_start_) + phase_);
  }
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - Value(x.time(), x.left_limit());
  }
  void Start(core::StartValues& s) const override { s.out(kY) = offset_; }
  void Breakpoints(double, double, std::vector<double>& out) const override { out.push_back(t_start_); }
  double OutputNominal(int) const override { return PeakNominal(offset_, amplitude_); }

 private:
  double amplitude_, omega_, phase_, offset_, t_start_;
};

}  // namespace hydromech::signal
