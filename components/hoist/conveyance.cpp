#include "components/hoist/conveyance.hpp"

namespace hydromech::hoist {

Conveyance::Conveyance(const core::Parameters& p)
    : Component(p), mass_(p.Get(kM) + p.Get(kPayload)), g_(p.Get(kG)), v0_(p.Get(kV0)), s0_(p.Get(kS0)) {}

void Conveyance::Start(core::StartValues& s) const {
  s.s(kRope) = s0_;  // NaN when not given: no opinion
  s.s_dot(kRope) = v0_;
  s.var(kV) = v0_;
}

}  // namespace hydromech::hoist
