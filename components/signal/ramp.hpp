#pragma once
#include <vector>

#include "core/component.hpp"

namespace hydromech::signal {

/// Ramp: y = offset before t_start, rising linearly by `height` over `duration`, then
/// offset + height. Both corners (t_start, t_start + duration) are breakpoints.
class Ramp final : public core::Component<Ramp> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "signal.Ramp",
      .doc = "Ramp: offset before t_start, offset + height (t - t_start)/duration during, offset + height "
             "after t_start + duration; both corners are breakpoints.",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"height", "", "total change", 1.0},
                 {"duration", "s", "time of the rise", core::kRequired, 0.0},
                 {"offset", "", "value before t_start", 0.0},
                 {"t_start", "s", "start of the rise", 0.0}}};

  explicit Ramp(const core::Parameters& p);

  double Value(double t) const;  // continuous: no left limit needed
  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(0) = x.in(0) - Value(x.time());
  }
  void Start(double* y, double*) const override { y[0] = offset_; }
  double OutputNominal(int) const override;
  void Breakpoints(double, double, std::vector<double>& out) const override {
    out.push_back(t_start_);
    out.push_back(t_start_ + duration_);
  }

 private:
  double height_, duration_, offset_, t_start_;
};

}  // namespace hydromech::signal
