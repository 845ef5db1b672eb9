#include "components/hydraulic/pump.hpp"

namespace hydromech::hydraulic {

Pump::Pump(const core::Parameters& p)
    : Component(p),
      q_max_(p.Get(kQMax)),
      p_set_(p.Get(kPSet)),
      p_band_(p.Get(kPBand)),
      g_leak_(p.GetOr(kGLeak, (1.0 - p.Get(kEtaV)) * p.Get(kQMax) / p.Get(kPSet))),
      tau_(p.Get(kTau)),
      eps0_(p.Get(kEps0)),
      f_(p.Get(kF)) {
  if (!(p_band_ <= p_set_)) p.Fail(kPBand, "must not exceed p_set");
}

}  // namespace hydromech::hydraulic
