#include "components/sensor/force.hpp"

namespace hydromech::sensor {

void Force::DeclarePattern(core::Pattern& p) const {
  p.Only(kA, {kForce});  // through(a) = f
  p.Only(kB, {kForce});  // through(b) = -f
  p.Only(kF, {kF, kForce});
  p.Only(kForce, {kA, kB});  // s_a = s_b
}

}  // namespace hydromech::sensor
