#include "components/mechanical/hard_stop.hpp"

namespace hydromech::mechanical {

HardStop::HardStop(const core::Parameters& p)
    : Component(p), K_(p.Get(kK)), s_stop_(p.Get(kSStop)), side_(p.Get(kSide)), d_(p.Get(kD)) {
  if (side_ != -1.0 && side_ != 1.0) p.Fail(kSide, "must be -1 or +1");
}

}  // namespace hydromech::mechanical
