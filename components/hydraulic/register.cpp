#include "components/hydraulic/chamber.hpp"
#include "components/hydraulic/laminar_restriction.hpp"
#include "components/hydraulic/orifice.hpp"
#include "components/hydraulic/piston.hpp"
#include "components/hydraulic/pressure_source.hpp"
#include "components/hydraulic/tank.hpp"
#include "components/hydraulic/volume.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterHydraulic(core::Registry& r) {
  r.Add<hydraulic::PressureSource>();
  r.Add<hydraulic::Tank>();
  r.Add<hydraulic::Volume>();
  r.Add<hydraulic::LaminarRestriction>();
  r.Add<hydraulic::Orifice>();
  r.Add<hydraulic::Piston>();
  r.Add<hydraulic::Chamber>();
}

}  // namespace hydromech
