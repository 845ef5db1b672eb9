#include "components/mechanical/friction.hpp"

namespace hydromech::mechanical {

Friction::Friction(const core::Parameters& p)
    : Component(p),
      Fc_(p.Real("Fc")),
      Fs_(p.Given("Fs") ? p.Real("Fs") : Fc_),
      v_eps_(p.Real("v_eps")),
      stick_slip_(p.Text("model") == "stick-slip") {
  if (!(v_eps_ > 0.0)) p.Fail("v_eps", "must be positive");
  if (!stick_slip_ && p.Text("model") != "tanh") p.Fail("model", "must be \"stick-slip\" or \"tanh\"");
  if (Fs_ < Fc_) p.Fail("Fs", "the static friction force must not be below Fc");
  law_ = StickSlip{p.Real("k_stick"), p.Real("d_stick"), kState};
  if (!(law_.k > 0.0)) p.Fail("k_stick", "must be positive");
}

void Friction::InitialModes(const core::Locals<double>& x, const double*, double* modes) const {
  law_.Initial(x.across(kB) - x.across(kA), x.across_dot(kB) - x.across_dot(kA), v_eps_, modes);
}

void Friction::OnEvent(const core::Locals<double>& x, const bool* crossed, double* modes) const {
  law_.Event(x.across(kB) - x.across(kA), x.across_dot(kB) - x.across_dot(kA), Fc_, crossed, modes);
}

}  // namespace hydromech::mechanical
