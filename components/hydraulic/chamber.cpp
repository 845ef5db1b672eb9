#include "components/hydraulic/chamber.hpp"

namespace hydromech::hydraulic {

Chamber::Chamber(const core::Parameters& p)
    : Component(p),
      signed_area_(piston::SignedArea(p)),
      V_dead_(p.Get(kVDead)),
      s0_(p.Get(kS0)),
      V_floor_(1e-3 * V_dead_),
      fluid_(p.shared_fluid()) {}

}  // namespace hydromech::hydraulic
