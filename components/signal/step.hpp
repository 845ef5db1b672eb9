#pragma once
#include <algorithm>
#include <cmath>

#include "core/component.hpp"

namespace hydromech::signal {

/// Step y = offset for t < t_step, offset + height after. t_step is a breakpoint:
/// the solver stops there and re-initialises, at t_step the left value is seen first.
class Step final : public core::Component<Step> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "signal.Step",
      .doc = "Step: y = offset before t_step, offset + height from t_step on (a solver breakpoint).",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"offset", "", "value before the step", 0.0},
                 {"height", "", "size of the step", 1.0},
                 {"t_step", "s", "time of the step", 0.0}}};

  explicit Step(const core::Parameters& p)
      : Component(p), offset_(p.Real("offset")), height_(p.Real("height")), t_step_(p.Real("t_step")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(0) = x.in(0) - (x.Before(t_step_) ? offset_ : offset_ + height_);
  }
  void Start(double* y, double*) const override { y[0] = offset_; }
  void Breakpoints(double, double, std::vector<double>& out) const override { out.push_back(t_step_); }
  double OutputNominal(int) const override {
    const double m = std::max(std::abs(offset_), std::abs(offset_ + height_));
    return m > 0.0 ? m : 1.0;
  }

 private:
  double offset_, height_, t_step_;
};

}  // namespace hydromech::signal
