#include "components/signal/rate_limiter.hpp"

#include <cmath>

namespace hydromech::signal {

RateLimiter::RateLimiter(const core::Parameters& p)
    : Component(p),
      rate_(p.Get(kRate)),
      falling_(p.GetOr(kFallingRate, rate_)),
      tau_(p.Get(kTau)),
      y0_(p.GetOr(kY0, std::nan(""))) {}

void RateLimiter::DeclarePattern(core::Pattern& p) const {
  p.None(kU);  // an input slot carries no equation
  p.Only(kY, {kY, kX});
  p.Only(kX, {kX, kU});
}

}  // namespace hydromech::signal
