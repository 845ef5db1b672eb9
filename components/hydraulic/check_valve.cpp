#include "components/hydraulic/check_valve.hpp"

namespace hydromech::hydraulic {

CheckValve::CheckValve(const core::Parameters& p) : Component(p), p_crack_(p.Get(kPCrack)) {
  valve_.law = ReadFlowLaw(p);
  valve_.p_range = p.Get(kPRange);
  valve_.f = p.Get(kF);
  valve_.a_max = ReadMaxArea(p, valve_.law, kQNom, p_crack_ + valve_.p_range);
  valve_.a_leak = ReadLeakArea(p, kALeak, valve_.a_max);
}

}  // namespace hydromech::hydraulic
