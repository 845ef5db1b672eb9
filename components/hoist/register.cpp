#include "components/hoist/conveyance.hpp"
#include "components/hoist/pulley.hpp"
#include "components/hoist/rigid_hoist.hpp"
#include "components/hoist/rope.hpp"
#include "components/hoist/tail_rope.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterHoist(core::Registry& r) {
  r.Add<hoist::Pulley>();
  r.Add<hoist::Rope>();
  r.Add<hoist::Conveyance>();
  r.Add<hoist::TailRope>();
  r.Add<hoist::RigidHoist>();
}

}  // namespace hydromech
