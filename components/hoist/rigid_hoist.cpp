#include "components/hoist/rigid_hoist.hpp"

namespace hydromech::hoist {

RigidHoist::RigidHoist(const core::Parameters& p)
    : Component(p),
      r_(p.Get(kR)),
      M1_(p.Get(kM1)),
      M2_(p.Get(kM2)),
      head_per_length_(p.Get(kNh) * p.Get(kMh)),
      tail_per_length_(p.Get(kNt) * p.Get(kMt)),
      L10_(p.Get(kL10)),
      L20_(p.Get(kL20)),
      H_(p.Get(kH)),
      euler_(std::exp(p.Get(kMu) * p.Get(kAlpha))),
      t_floor_(p.Get(kTFloor)),
      w0_(p.Get(kW0)),
      phi0_(p.Get(kPhi0)),
      g_(p.Get(kG)),
      J_eq_(p.Get(kJ) + r_ * r_ *
                            (M1_ + M2_ + head_per_length_ * (L10_ + L20_) + tail_per_length_ * (2.0 * H_ - L10_ - L20_))) {
  if (L10_ > H_) p.Fail(kL10, "must not exceed the tail loop depth H");
  if (L20_ > H_) p.Fail(kL20, "must not exceed the tail loop depth H");
}

void RigidHoist::Start(core::StartValues& s) const {
  s.phi(kHub) = phi0_;
  s.phi_dot(kHub) = w0_;
  s.var(kW) = w0_;
  s.out(kWOut) = w0_;
  s.out(kZ1) = L10_;
}

}  // namespace hydromech::hoist
