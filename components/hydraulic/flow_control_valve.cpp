#include "components/hydraulic/flow_control_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

FlowControlValve::FlowControlValve(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      a_o_(0.0),
      dp_set_(p.Real("dp_set")),
      dp_range_(p.Real("dp_range")),
      a_c_max_(0.0),
      a_leak_(0.0),
      f_(p.Real("f")),
      q_scale_(0.0) {
  if (!(dp_set_ > 0.0)) p.Fail("dp_set", "must be positive");
  if (!(dp_range_ > 0.0)) p.Fail("dp_range", "must be positive");
  if (p.Given("q_set") && p.Given("A_o")) p.Fail("A_o", "give either q_set or A_o, not both");
  if (p.Given("q_set")) {
    if (!(p.Real("q_set") > 0.0)) p.Fail("q_set", "must be positive");
    a_o_ = law_.AreaFor(p.Real("q_set"), dp_set_ + dp_range_);
  } else if (p.Given("A_o")) {
    a_o_ = p.Real("A_o");
    if (!(a_o_ > 0.0)) p.Fail("A_o", "must be positive");
  }
  if (p.Given("A_c_max")) {
    a_c_max_ = p.Real("A_c_max");
  } else if (a_o_ > 0.0) {
    a_c_max_ = 3.0 * a_o_;
  } else {
    p.Fail("A_c_max", "give A_c_max when the metering area comes from the input (no q_set or A_o)");
  }
  if (!(a_c_max_ > 0.0)) p.Fail("A_c_max", "must be positive");
  a_leak_ = ReadLeakArea(p, a_c_max_);
  q_scale_ = law_(dp_set_ + dp_range_, a_o_ > 0.0 ? a_o_ : a_c_max_);
}

}  // namespace hydromech::hydraulic
