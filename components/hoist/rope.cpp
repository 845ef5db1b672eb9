#include "components/hoist/rope.hpp"

namespace hydromech::hoist {

Rope::Rope(const core::Parameters& p)
    : Component(p),
      nEA_(p.Get(kN) * p.Get(kEA)),
      L0_(p.Get(kL0)),
      m_end_(0.5 * p.Get(kN) * p.Get(kM) * p.Get(kL0)),
      m_top_(p.Get(kLump) == "ends" ? m_end_ : 0.0),
      weight_per_length_(p.Get(kN) * p.Get(kM) * p.Get(kG)),
      zeta_(p.Get(kZeta)),
      M_(p.GetOr(kMHang, 0.0)),
      c_(p.GetOr(kC, 0.0)),
      v0_(p.Get(kV0)),
      c_given_(p.Given(kC)) {}

void Rope::Start(core::StartValues& s) const {
  s.var(kVTop) = v0_;
  s.var(kVBottom) = v0_;
  s.s_dot(kTop) = v0_;
  s.s_dot(kBottom) = v0_;
}

void Rope::DeclarePattern(core::Pattern& p) const {
  p.Only(kVTop, {kVTop, kTop});
  p.Only(kVBottom, {kVBottom, kBottom});
  p.Only(kTop, {kTop, kBottom, kVTop, kVBottom});
  p.Only(kBottom, {kTop, kBottom, kVTop, kVBottom});
  p.Only(kTOut, {kTOut, kTop, kBottom, kVTop, kVBottom});
}

}  // namespace hydromech::hoist
