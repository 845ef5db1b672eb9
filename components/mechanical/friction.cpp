#include "components/mechanical/friction.hpp"

namespace hydromech::mechanical {

Friction::Friction(const core::Parameters& p) : Component(p), Fc_(p.Real("Fc")), v_eps_(p.Real("v_eps")) {
  if (!(v_eps_ > 0.0)) p.Fail("v_eps", "must be positive");
}

}  // namespace hydromech::mechanical
