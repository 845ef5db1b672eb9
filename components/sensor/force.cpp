#include "components/sensor/force.hpp"

namespace hydromech::sensor {

bool Force::MayDepend(int r, int c) const {
  const int f = num_ports();
  if (r == kA || r == kB) return c == f;
  if (r == kF) return c == kF || c == f;
  if (r == f) return c == kA || c == kB;
  return false;
}

}  // namespace hydromech::sensor
