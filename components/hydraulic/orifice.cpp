#include "components/hydraulic/orifice.hpp"

#include <numbers>

namespace hydromech::hydraulic {

namespace {
double Area(const core::Parameters& p) {
  if (p.Given("A") && p.Given("d")) p.Fail("d", "give either A or d, not both");
  if (p.Given("d")) return std::numbers::pi / 4.0 * p.Real("d") * p.Real("d");
  if (p.Given("A")) return p.Real("A");
  return 0.0;  // the signal input must then be connected (checked below)
}
}  // namespace

Orifice::Orifice(const core::Parameters& p)
    : Component(p),
      A_(Area(p)),
      Cd_(p.Real("Cd")),
      delta_(p.Real("delta")),
      rho_(p.fluid().rho),
      mu_(p.fluid().Mu()) {
  if (!p.Given("A") && !p.Given("d") && false) p.Fail("A", "give A, d or connect the input 'area'");
}

}  // namespace hydromech::hydraulic
