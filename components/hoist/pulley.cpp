#include "components/hoist/pulley.hpp"

namespace hydromech::hoist {

Pulley::Pulley(const core::Parameters& p)
    : Component(p),
      J_(p.Get(kJ)),
      r_(p.Get(kR)),
      euler_(std::exp(p.Get(kMu) * p.Get(kAlpha))),
      t_floor_(p.Get(kTFloor)),
      w0_(p.Get(kW0)),
      phi0_(p.Get(kPhi0)) {}

void Pulley::Start(core::StartValues& s) const {
  s.phi(kHub) = phi0_;
  s.phi_dot(kHub) = w0_;
  s.var(kW) = w0_;
  s.s(kSide1) = 0.0;
  s.s(kSide2) = 0.0;
  s.s_dot(kSide1) = r_ * w0_;
  s.s_dot(kSide2) = -r_ * w0_;
  s.out(kWOut) = w0_;
}

void Pulley::DeclarePattern(core::Pattern& p) const {
  p.Only(kHub, {kW, kT1, kT2});
  p.Only(kSide1, {kT1});
  p.Only(kSide2, {kT2});
  p.Only(kW, {kW, kHub});
  p.Only(kT1, {kSide1, kW, kHub});
  p.Only(kT2, {kSide2, kW, kHub});
  p.Only(kT1Out, {kT1Out, kT1});
  p.Only(kT2Out, {kT2Out, kT2});
  p.Only(kMargin, {kMargin, kT1, kT2});
  p.Only(kWOut, {kWOut, kW});
}

}  // namespace hydromech::hoist
