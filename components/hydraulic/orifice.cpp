#include "components/hydraulic/orifice.hpp"

#include <numbers>

namespace hydromech::hydraulic {

Orifice::Orifice(const core::Parameters& p)
    : Component(p),
      // 0 when the input `area` gives the opening (the core checks that it is connected).
      A_(p.Given(kD) ? std::numbers::pi / 4.0 * p.Get(kD) * p.Get(kD) : p.GetOr(kAreaParam, 0.0)),
      Cd_(p.Get(kCd)),
      delta_(p.Get(kDelta)),
      rho_(p.fluid().rho),
      mu_(p.fluid().Mu()) {}

}  // namespace hydromech::hydraulic
