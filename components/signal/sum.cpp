#include "components/signal/sum.hpp"

namespace hydromech::signal {

Sum::Sum(const core::Parameters& p) : Component(p), params_(p) {
  const std::string& s = p.Text("signs");
  if (s.size() < 2 || s.size() > static_cast<size_t>(kMaxInputs)) {
    p.Fail("signs", "needs 2 to 8 signs, one per input, got \"" + s + "\"");
  }
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '+' && s[i] != '-') p.Fail("signs", "expected only '+' and '-', got \"" + s + "\"");
    sign_[i] = s[i] == '+' ? 1.0 : -1.0;
  }
  n_ = static_cast<int>(s.size());
}

void Sum::Start(double*, double*) const {
  for (int i = 2; i < kMaxInputs; ++i) {
    const bool used = i < n_;
    if (used == Connected(1 + i)) continue;
    std::string message = "has ";
    message += std::to_string(n_);
    message += used ? " signs but " : " signs, so ";
    message += kDeclaration.ports[1 + i].name;
    message += used ? " must be connected" : " must stay unconnected";
    params_.Fail("signs", message);
  }
}

}  // namespace hydromech::signal
