#include "components/signal/sum.hpp"

namespace hydromech::signal {

Sum::Sum(const core::Parameters& p) : Component(p) {
  const std::string& s = p.Get(kSigns);
  if (s.size() < 2 || s.size() > static_cast<size_t>(kMaxInputs)) {
    p.Fail(kSigns, "needs 2 to 8 signs, one per input, got \"" + s + "\"");
  }
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '+' && s[i] != '-') p.Fail(kSigns, "expected only '+' and '-', got \"" + s + "\"");
    sign_[i] = s[i] == '+' ? 1.0 : -1.0;
  }
  n_ = static_cast<int>(s.size());
}

void Sum::CheckConnections() const {
  for (int i = 2; i < kMaxInputs; ++i) {  // u1 and u2 are required inputs (the network checks them)
    const bool used = i < n_;
    if (used == Connected(kU[i])) continue;
    const std::string input = kU[i].name;
    FailParameter(kSigns, "has " + std::to_string(n_) +
                              (used ? " signs but " + input + " must be connected"
                                    : " signs, so " + input + " must stay unconnected"));
  }
}

void Sum::DeclarePattern(core::Pattern& p) const {
  for (core::SignalIn u : kU) p.None(u);  // the input slots carry no equation
  p.Only(kY, {kY});                       // y - sum_i s_i u_i over the inputs in use
  for (int i = 0; i < n_; ++i) p.Add(kY, kU[i]);
}

}  // namespace hydromech::signal
