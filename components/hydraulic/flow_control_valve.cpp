#include "components/hydraulic/flow_control_valve.hpp"

#include <cmath>

namespace hydromech::hydraulic {

FlowControlValve::FlowControlValve(const core::Parameters& p)
    : Component(p),
      law_(ReadFlowLaw(p)),
      a_o_(0.0),
      dp_set_(p.Get(kDpSet)),
      dp_range_(p.Get(kDpRange)),
      a_c_max_(0.0),
      a_leak_(0.0),
      f_(p.Get(kF)),
      q_scale_(0.0) {
  // At most one of q_set and A_o (the core checks the alternatives); none: the input gives the area.
  if (p.Given(kQSet)) a_o_ = law_.AreaFor(p.Get(kQSet), dp_set_ + dp_range_);
  if (p.Given(kAO)) a_o_ = p.Get(kAO);
  if (p.Given(kACMax)) {
    a_c_max_ = p.Get(kACMax);
  } else if (a_o_ > 0.0) {
    a_c_max_ = 3.0 * a_o_;
  } else {
    p.Fail(kACMax, "give A_c_max when the metering area comes from the input (no q_set or A_o)");
  }
  a_leak_ = ReadLeakArea(p, kALeak, a_c_max_);
  q_scale_ = law_(dp_set_ + dp_range_, a_o_ > 0.0 ? a_o_ : a_c_max_);
}

}  // namespace hydromech::hydraulic
