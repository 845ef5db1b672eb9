#include "components/mechanical/damper.hpp"
#include "components/mechanical/fixed.hpp"
#include "components/mechanical/force_source.hpp"
#include "components/mechanical/mass.hpp"
#include "components/mechanical/spring.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterMechanical(core::Registry& r) {
  r.Add<mechanical::Fixed>();
  r.Add<mechanical::Mass>();
  r.Add<mechanical::Spring>();
  r.Add<mechanical::Damper>();
  r.Add<mechanical::ForceSource>();
}

}  // namespace hydromech
