#include "components/signal/derivative.hpp"

namespace hydromech::signal {

Derivative::Derivative(const core::Parameters& p)
    : Component(p), T_(p.Get(kT)), k_(p.Get(kK)), x0_(p.GetOr(kX0, std::nan(""))) {}

void Derivative::DeclarePattern(core::Pattern& p) const {
  p.None(kU);  // an input slot carries no equation
  p.Only(kY, {kY, kU, kX});
  p.Only(kX, {kX, kU});
}

}  // namespace hydromech::signal
