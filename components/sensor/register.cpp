#include "components/register.hpp"
#include "components/sensor/angle.hpp"
#include "components/sensor/angular_velocity.hpp"
#include "components/sensor/force.hpp"
#include "components/sensor/position.hpp"
#include "components/sensor/pressure.hpp"

namespace hydromech {

void RegisterSensor(core::Registry& r) {
  r.Add<sensor::Pressure>();
  r.Add<sensor::Position>();
  r.Add<sensor::Force>();
  r.Add<sensor::Angle>();
  r.Add<sensor::AngularVelocity>();
}

}  // namespace hydromech
