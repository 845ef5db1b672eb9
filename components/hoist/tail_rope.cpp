#include "components/hoist/tail_rope.hpp"

namespace hydromech::hoist {

TailRope::TailRope(const core::Parameters& p)
    : Component(p),
      weight_per_length_(p.Get(kN) * p.Get(kM) * p.Get(kG)),
      below_a_(p.Get(kH) - p.Get(kZ1)),
      below_b_(p.Get(kH) - p.Get(kZ2)),
      m_end_(0.5 * p.Get(kN) * p.Get(kM) * (below_a_ + below_b_)),
      v0_(p.Get(kV0)) {
  if (below_a_ <= 0.0) p.Fail(kZ1, "must be smaller than the loop depth H");
  if (below_b_ <= 0.0) p.Fail(kZ2, "must be smaller than the loop depth H");
}

void TailRope::Start(core::StartValues& s) const {
  s.var(kVA) = v0_;
  s.var(kVB) = -v0_;
  s.s_dot(kA) = v0_;
  s.s_dot(kB) = -v0_;
}

void TailRope::DeclarePattern(core::Pattern& p) const {
  p.Only(kVA, {kVA, kA});
  p.Only(kVB, {kVB, kB});
  p.Only(kA, {kA, kVA});
  p.Only(kB, {kB, kVB});
}

}  // namespace hydromech::hoist
