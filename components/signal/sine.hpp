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
  static inline const core::Declaration kDeclaration{
      .type = "signal.Sine",
      .doc = "Sine: y = offset + amplitude sin(2 pi frequency (t - t_start) + phase) from t_start "
             "(a breakpoint) on, offset before.",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"amplitude", "", "amplitude", 1.0},
                 {"frequency", "Hz", "frequency", core::kRequired, 0.0},
                 {"phase", "rad", "phase at t_start", 0.0},
                 {"offset", "", "value added to the sine (and the value before t_start)", 0.0},
                 {"t_start", "s", "start time", 0.0}}};

  explicit Sine(const core::Parameters& p)
      : Component(p),
        amplitude_(p.Real("amplitude")),
        omega_(2.0 * std::numbers::pi * p.Real("frequency")),
        phase_(p.Real("phase")),
        offset_(p.Real("offset")),
        t_start_(p.Real("t_start")) {}

  double Value(double t, bool left) const {
    const bool before = t < t_start_ || (t == t_start_ && left);
    return before ? offset_ : offset_ + amplitude_ * std::sin(omega_ * (t - t_start_) + phase_);
  }
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(0) = x.in(0) - Value(x.time(), x.left_limit());
  }
  void Start(double* y, double*) const override { y[0] = offset_; }
  void Breakpoints(double, double, std::vector<double>& out) const override { out.push_back(t_start_); }
  double OutputNominal(int) const override { return PeakNominal(offset_, amplitude_); }

 private:
  double amplitude_, omega_, phase_, offset_, t_start_;
};

}  // namespace hydromech::signal
