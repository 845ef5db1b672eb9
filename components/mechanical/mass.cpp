#include "components/mechanical/mass.hpp"

namespace hydromech::mechanical {

Mass::Mass(const core::Parameters& p) : Component(p), m_(p.Get(kM)), s0_(p.Get(kS0)), v0_(p.Get(kV0)) {}

void Mass::Start(core::StartValues& s) const {
  s.s(kFlange) = s0_;  // NaN when not given: no opinion
  s.var(kV) = v0_;
  s.s_dot(kFlange) = v0_;
}

}  // namespace hydromech::mechanical
