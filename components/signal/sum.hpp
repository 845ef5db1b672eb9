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
  static constexpr core::SignalOut kY{0, "y", "output"};
  static constexpr std::array<core::SignalIn, kMaxInputs> kU = {
      core::SignalIn{1, "u1", "input 1"},
      core::SignalIn{2, "u2", "input 2"},
      core::SignalIn{3, "u3", "input 3 (when signs has 3 or more)"}.Optional(),
      core::SignalIn{4, "u4", "input 4"}.Optional(),
      core::SignalIn{5, "u5", "input 5"}.Optional(),
      core::SignalIn{6, "u6", "input 6"}.Optional(),
      core::SignalIn{7, "u7", "input 7"}.Optional(),
      core::SignalIn{8, "u8", "input 8"}.Optional()};
  // Only '+' and '-', 2 to 8 of them: checked by the constructor.
  static inline const core::TextParam kSigns = core::Text("signs", "one '+' or '-' per input").Default("++");
  static inline const core::Declaration kDeclaration{
      .type = "signal.Sum",
      .doc = "Sum: y = s1 u1 + s2 u2 + ... with the signs of the text `signs` (\"+-\": u1 - u2), 2 to 8 inputs.",
      .ports = {kY, kU[0], kU[1], kU[2], kU[3], kU[4], kU[5], kU[6], kU[7]},
      .params = {kSigns}};

  explicit Sum(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    T y = x.out(kY);
    for (int i = 0; i < n_; ++i) y = y - sign_[i] * x.in(kU[i]);
    eq.output(kY) = y;
  }
  /// Exactly the inputs named by `signs` are connected.
  void CheckConnections() const override;
  void DeclarePattern(core::Pattern& p) const override;

 private:
  int n_ = 0;
  std::array<double, kMaxInputs> sign_{};
};

}  // namespace hydromech::signal
