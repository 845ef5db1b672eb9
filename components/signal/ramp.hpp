#pragma once
#include <vector>

#include "core/component.hpp"

namespace hydromech::signal {

/// Ramp: y = offset before t_start, rising linearly by `height` over `duration`, then
/// offset + height. Both corners (t_start, t_start + duration) are breakpoints. duration > 0
/// (a jump is a signal.Step).
class Ramp final : public core::Component<Ramp> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::RealParam kHeight = core::Real("height", "", "total change").Default(1.0);
  static inline const core::RealParam kDuration = core::Real("duration", "s", "time of the rise").Positive();
  static inline const core::RealParam kOffset = core::Real("offset", "", "value before t_start").Default(0.0);
  static inline const core::RealParam kTStart = core::Real("t_start", "s", "start of the rise").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "signal.Ramp",
      .doc = "Ramp: offset before t_start, offset + height (t - t_start)/duration during, offset + height "
             "after t_start + duration; both corners are breakpoints.",
      .ports = {kY},
      .params = {kHeight, kDuration, kOffset, kTStart}};

  explicit Ramp(const core::Parameters& p);

  double Value(double t) const;  // continuous: no left limit needed
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - Value(x.time());
  }
  void Start(core::StartValues& s) const override { s.out(kY) = offset_; }
  double OutputNominal(int) const override;
  void Breakpoints(double, double, std::vector<double>& out) const override {
    out.push_back(t_start_);
    out.push_back(t_start_ + duration_);
  }

 private:
  double height_, duration_, offset_, t_start_;
};

}  // namespace hydromech::signal
