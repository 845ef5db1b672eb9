#include "components/register.hpp"

namespace hydromech {

void RegisterAll(core::Registry& r) {
  RegisterHydraulic(r);
  RegisterMechanical(r);
  RegisterSignal(r);
  RegisterSensor(r);
  RegisterBrake(r);
  RegisterHoist(r);
}

const core::Registry& DefaultRegistry() {
  static const core::Registry registry = [] {
    core::Registry r;
    RegisterAll(r);
    return r;
  }();
  return registry;
}

}  // namespace hydromech
