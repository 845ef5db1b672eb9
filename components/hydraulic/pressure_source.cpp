#include "components/hydraulic/pressure_source.hpp"

namespace hydromech::hydraulic {

PressureSource::PressureSource(const core::Parameters& p) : Component(p), p_(p.Get(kP)) {}

void PressureSource::Start(core::StartValues& s) const {
  if (!Connected(kIn)) s.p(kA) = p_;
}

void PressureSource::DeclarePattern(core::Pattern& p) const {
  p.Only(kA, {kQ});
  p.Only(kQ, {kA, kIn});
  p.None(kIn);  // the input slot carries no equation
}

}  // namespace hydromech::hydraulic
