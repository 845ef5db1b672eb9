#pragma once
#include "core/registry.hpp"

namespace hydromech {

void RegisterHydraulic(core::Registry& r);
void RegisterMechanical(core::Registry& r);
void RegisterSignal(core::Registry& r);
void RegisterSensor(core::Registry& r);
void RegisterBrake(core::Registry& r);
void RegisterHoist(core::Registry& r);

/// Every component type of the library.
void RegisterAll(core::Registry& r);
/// The registry with every type, built once.
const core::Registry& DefaultRegistry();

}  // namespace hydromech
