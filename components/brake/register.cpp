#include "components/register.hpp"

namespace hydromech {

void RegisterBrake(core::Registry&) {}

}  // namespace hydromech
