#include "components/mechanical/hard_stop.hpp"

namespace hydromech::mechanical {

HardStop::HardStop(const core::Parameters& p)
    : Component(p), K_(p.Real("K")), s_stop_(p.Real("s_stop")), side_(p.Real("side")), d_(p.Real("d")) {
  if (side_ != -1.0 && side_ != 1.0) p.Fail("side", "must be -1 or +1");
}

}  // namespace hydromech::mechanical
