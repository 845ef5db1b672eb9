#include "components/hydraulic/laminar_restriction.hpp"

#include <cmath>
#include <numbers>

namespace hydromech::hydraulic {

namespace {
double Conductance(const core::Parameters& p) {
  const bool g = p.Given("G");
  const bool pipe = p.Given("L") || p.Given("d");
  if (g == pipe) p.Fail(g ? "G" : "L", "give either G or both L and d");
  if (g) return p.Real("G");
  if (!p.Given("L") || !p.Given("d")) p.Fail(p.Given("L") ? "d" : "L", "a pipe needs both L and d");
  const double d = p.Real("d");
  if (!(p.Real("L") > 0.0)) p.Fail("L", "must be positive");
  return std::numbers::pi * d * d * d * d / (128.0 * p.fluid().Mu() * p.Real("L"));
}
}  // namespace

LaminarRestriction::LaminarRestriction(const core::Parameters& p) : Component(p), G_(Conductance(p)) {}

}  // namespace hydromech::hydraulic
