#include "components/hydraulic/directional_valve22.hpp"

#include <cmath>

namespace hydromech::hydraulic {

DirectionalValve22::DirectionalValve22(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      a_max_(ReadMaxArea(p, law_, kQNom, p.Get(kDpNom))),
      a_leak_(ReadLeakArea(p, kALeak, a_max_)),
      t_switch_(p.Get(kTSwitch)),
      overlap_(p.Get(kOverlap)),
      threshold_(p.Get(kThreshold)),
      u_(p.Get(kU)),
      s0_(p.Get(kS0)),  // NaN when not given
      f_(p.Get(kF)),
      normally_open_(p.Get(kNormally) == "open"),
      ramp_(p.Get(kActuator) == "ramp") {}

void DirectionalValve22::Start(core::StartValues& s) const {
  if (!std::isnan(s0_)) {
    s.var(kS) = s0_;
  } else if (!Connected(kCmd)) {
    s.var(kS) = u_ > threshold_ ? 1.0 : 0.0;
  }
}

}  // namespace hydromech::hydraulic
