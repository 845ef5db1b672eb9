#include "components/mechanical/brake_lining.hpp"
#include "components/mechanical/damper.hpp"
#include "components/mechanical/disc_spring_stack.hpp"
#include "components/mechanical/fixed.hpp"
#include "components/mechanical/force_source.hpp"
#include "components/mechanical/friction.hpp"
#include "components/mechanical/gap.hpp"
#include "components/mechanical/hard_stop.hpp"
#include "components/mechanical/inertia.hpp"
#include "components/mechanical/mass.hpp"
#include "components/mechanical/spring.hpp"
#include "components/mechanical/torque_source.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterMechanical(core::Registry& r) {
  r.Add<mechanical::Fixed>();
  r.Add<mechanical::Mass>();
  r.Add<mechanical::Spring>();
  r.Add<mechanical::Damper>();
  r.Add<mechanical::ForceSource>();
  r.Add<mechanical::TorqueSource>();
  r.Add<mechanical::DiscSpringStack>();
  r.Add<mechanical::BrakeLining>();
  r.Add<mechanical::HardStop>();
  r.Add<mechanical::Gap>();
  r.Add<mechanical::Friction>();
  r.Add<mechanical::Inertia>();
}

}  // namespace hydromech
