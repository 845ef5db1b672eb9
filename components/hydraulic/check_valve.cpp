#include "components/hydraulic/check_valve.hpp"

namespace hydromech::hydraulic {

CheckValve::CheckValve(const core::Parameters& p) : Component(p), p_crack_(p.Real("p_crack")) {
  valve_.law = ReadFlowLaw(p);
  valve_.p_range = p.Real("p_range");
  if (!(valve_.p_range > 0.0)) p.Fail("p_range", "must be positive");
  valve_.f = p.Real("f");
  valve_.a_max = ReadMaxArea(p, valve_.law, p_crack_ + valve_.p_range);
  valve_.a_leak = ReadLeakArea(p, valve_.a_max);
}

}  // namespace hydromech::hydraulic
