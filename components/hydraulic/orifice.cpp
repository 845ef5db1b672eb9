#include "components/hydraulic/orifice.hpp"

#include <numbers>

namespace hydromech::hydraulic {

namespace {
double Area(const core::Parameters& p) {
  if (p.Given("A") && p.Given("d")) p.Fail("d", "give either A or d, not both");
  if (p.Given("d")) return std::numbers::pi / 4.0 * p.Real("d") * p.Real("d");
  if (p.Given("A")) return p.Real("A");
  return 0.0;  // the signal input must then be connected (checked in Start)
}
}  // namespace

Orifice::Orifice(const core::Parameters& p)
    : Component(p),
      params_(p),
      has_area_(p.Given("A") || p.Given("d")),
      A_(Area(p)),
      Cd_(p.Real("Cd")),
      delta_(p.Real("delta")),
      rho_(p.fluid().rho),
      mu_(p.fluid().Mu()) {
  if (!(Cd_ > 0.0)) p.Fail("Cd", "must be positive");
  if (!(delta_ > 0.0)) p.Fail("delta", "must be positive");
}

void Orifice::Start(double*, double*) const {
  if (!has_area_ && !Connected(kArea)) params_.Fail("A", "give A or d, or connect the signal input 'area'");
}

}  // namespace hydromech::hydraulic
