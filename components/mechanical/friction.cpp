#include "components/mechanical/friction.hpp"

namespace hydromech::mechanical {

Friction::Friction(const core::Parameters& p)
    : Component(p),
      Fc_(p.Get(kFc)),
      Fs_(p.GetOr(kFs, Fc_)),
      v_eps_(p.Get(kVEps)),
      stick_slip_(p.Get(kModel) == "stick-slip"),
      law_{.k = p.Get(kKStick), .d = p.Get(kDStick), .state = kState, .anchor = kAnchor} {
  if (Fs_ < Fc_) p.Fail(kFs, "the static friction force must not be below Fc");
}

void Friction::InitialModes(const core::Locals<double>& x, const double*, double* modes) const {
  law_.Initial(x.s(kB) - x.s(kA), x.s_dot(kB) - x.s_dot(kA), v_eps_, modes);
}

void Friction::OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const {
  law_.Event(x.s(kB) - x.s(kA), x.s_dot(kB) - x.s_dot(kA), Fc_, crossed, modes);
}

}  // namespace hydromech::mechanical
