#include "components/mechanical/inertia.hpp"

namespace hydromech::mechanical {

Inertia::Inertia(const core::Parameters& p) : Component(p), J_(p.Get(kJ)), phi0_(p.Get(kPhi0)), w0_(p.Get(kW0)) {}

void Inertia::Start(core::StartValues& s) const {
  s.phi(kFlange) = phi0_;
  s.var(kW) = w0_;
  s.phi_dot(kFlange) = w0_;
}

}  // namespace hydromech::mechanical
