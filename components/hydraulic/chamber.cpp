#include "components/hydraulic/chamber.hpp"

namespace hydromech::hydraulic {

Chamber::Chamber(const core::Parameters& p)
    : Component(p),
      signed_area_(Piston::SignedArea(p)),
      V_dead_(p.Real("V_dead")),
      s0_(p.Real("s0")),
      V_floor_(1e-3 * V_dead_),
      fluid_(p.fluid()) {}

}  // namespace hydromech::hydraulic
