#include "components/hydraulic/directional_valve22.hpp"

#include <cmath>

namespace hydromech::hydraulic {

DirectionalValve22::DirectionalValve22(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      a_max_(ReadMaxArea(p, law_, p.Real("dp_nom"))),
      a_leak_(ReadLeakArea(p, a_max_)),
      t_switch_(p.Real("t_switch")),
      overlap_(p.Real("overlap")),
      threshold_(p.Real("threshold")),
      u_(p.Real("u")),
      s0_(p.Given("s0") ? p.Real("s0") : std::nan("")),
      f_(p.Real("f")),
      normally_open_(false),
      ramp_(false) {
  const std::string& normally = p.Text("normally");
  if (normally != "closed" && normally != "open") p.Fail("normally", "expected closed or open");
  normally_open_ = normally == "open";
  const std::string& actuator = p.Text("actuator");
  if (actuator != "lag" && actuator != "ramp") p.Fail("actuator", "expected lag or ramp");
  ramp_ = actuator == "ramp";
  if (!(t_switch_ > 0.0)) p.Fail("t_switch", "must be positive");
}

void DirectionalValve22::Start(double* y, double*) const {
  if (!std::isnan(s0_)) {
    y[3] = s0_;
  } else if (!Connected(kCmd)) {
    y[3] = u_ > threshold_ ? 1.0 : 0.0;
  }
}

}  // namespace hydromech::hydraulic
