#include "components/brake/disc.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterBrake(core::Registry& r) { r.Add<brake::Disc>(); }

}  // namespace hydromech
