#pragma once
#include <algorithm>
#include <cmath>

#include "core/component.hpp"

namespace hydromech::signal {

/// Step y = offset for t < t_step, offset + height after. t_step is a breakpoint:
/// the solver stops there and re-initialises, at t_step the left value is seen first.
class Step final : public core::Component<Step> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kOffset = core::Real("offset", "", "value before the step").Default(0.0);
  static inline const core::RealParam kHeight = core::Real("height", "", "size of the step").Default(1.0);
  static inline const core::RealParam kTStep = core::Real("t_step", "s", "time of the step").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Step",
      .doc = "Step: y = offset before t_step, offset + height from t_step on (a solver breakpoint).",
      .ports = {kY},
      .params = {kOffset, kHeight, kTStep}};

  explicit Step(const core::Parameters& p)
      : Component(p), offset_(p.Get(kOffset)), height_(p.Get(kHeight)), t_step_(p.Get(kTStep)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - (x.Before(t_step_) ? offset_ : offset_ + height_);
  }
  void Start(core::StartValues& s) const override { s.out(kY) = offset_; }
  void Breakpoints(double, double, std::vector<double>& out) const override { out.push_back(t_step_); }
  double OutputNominal(int) const override {
    const double m = std::max(std::abs(offset_), std::abs(offset_ + height_));
    return m > 0.0 ? m : 1.0;
  }

 private:
  double offset_, height_, t_step_;
};

}  // namespace hydromech::signal
