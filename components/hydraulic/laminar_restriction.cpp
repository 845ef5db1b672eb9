#include "components/hydraulic/laminar_restriction.hpp"

#include <numbers>

namespace hydromech::hydraulic {

namespace {
double Conductance(const core::Parameters& p) {
  if (p.Given(LaminarRestriction::kG)) return p.Get(LaminarRestriction::kG);
  const double d = p.Get(LaminarRestriction::kD);
  return std::numbers::pi * d * d * d * d / (128.0 * p.fluid().Mu() * p.Get(LaminarRestriction::kL));
}
}  // namespace

LaminarRestriction::LaminarRestriction(const core::Parameters& p) : Component(p), G_(Conductance(p)) {}

}  // namespace hydromech::hydraulic
