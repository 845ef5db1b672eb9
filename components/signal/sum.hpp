#pragma once
#include <array>
#include <string>

#include "core/component.hpp"

namespace hydromech::signal {

/// Sum y = sum_i s_i u_i over the inputs u1 .. un, n = length of `signs` (2 to 8),
/// s_i = +1 for '+' and -1 for '-' ("+-" gives y = u1 - u2). Inputs u1 and u2 are
/// always used; u3 .. u8 exactly when `signs` reaches them (checked once the network
/// is built: a used input left open, or an unused one connected, is an error).
class Sum final : public core::Component<Sum> {
 public:
  static constexpr int kMaxInputs = 8;
  enum { kY };  // inputs u1 .. u8 are ports 1 .. 8
  static inline const core::Declaration kDeclaration{
      .type = "signal.Sum",
      .doc = "Sum: y = s1 u1 + s2 u2 + ... with the signs of the text `signs` (\"+-\": u1 - u2), 2 to 8 inputs.",
      .ports = {{"y", core::Domain::kSignalOut, "output"},
                {"u1", core::Domain::kSignalIn, "input 1"},
                {"u2", core::Domain::kSignalIn, "input 2"},
                {"u3", core::Domain::kSignalIn, "input 3 (when signs has 3 or more)", true},
                {"u4", core::Domain::kSignalIn, "input 4", true},
                {"u5", core::Domain::kSignalIn, "input 5", true},
                {"u6", core::Domain::kSignalIn, "input 6", true},
                {"u7", core::Domain::kSignalIn, "input 7", true},
                {"u8", core::Domain::kSignalIn, "input 8", true}},
      .params = {{"signs", "", "one '+' or '-' per input", core::kRequired, -core::kInf, core::kInf,
                  core::ParamKind::kText, "++"}}};

  explicit Sum(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    T y = x.in(kY);
    for (int i = 0; i < n_; ++i) y = y - sign_[i] * x.in(1 + i);
    eq.output(kY) = y;
  }
  /// Checks that exactly the inputs named by `signs` are connected.
  void Start(double* y, double* yp) const override;
  bool MayDepend(int r, int c) const override { return r == kY && c <= n_; }

 private:
  core::Parameters params_;  // for the deferred check in Start
  int n_ = 0;
  std::array<double, kMaxInputs> sign_{};
};

}  // namespace hydromech::signal
