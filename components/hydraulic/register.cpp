#include "components/hydraulic/chamber.hpp"
#include "components/hydraulic/flow_source.hpp"
#include "components/hydraulic/laminar_restriction.hpp"
#include "components/hydraulic/lumped_line.hpp"
#include "components/hydraulic/modal_line.hpp"
#include "components/hydraulic/orifice.hpp"
#include "components/hydraulic/piston.hpp"
#include "components/hydraulic/pressure_source.hpp"
#include "components/hydraulic/servo_valve.hpp"
#include "components/hydraulic/tank.hpp"
#include "components/hydraulic/volume.hpp"
#include "components/hydraulic/accumulator.hpp"
#include "components/hydraulic/check_valve.hpp"
#include "components/hydraulic/directional_valve22.hpp"
#include "components/hydraulic/flow_control_valve.hpp"
#include "components/hydraulic/pump.hpp"
#include "components/hydraulic/relief_valve.hpp"
#include "components/hydraulic/relief_valve_dynamic.hpp"
#include "components/register.hpp"

namespace hydromech {

void RegisterHydraulic(core::Registry& r) {
  r.Add<hydraulic::PressureSource>();
  r.Add<hydraulic::Tank>();
  r.Add<hydraulic::FlowSource>();
  r.Add<hydraulic::ModalLine>();
  r.Add<hydraulic::LumpedLine>();
  r.Add<hydraulic::Volume>();
  r.Add<hydraulic::LaminarRestriction>();
  r.Add<hydraulic::Orifice>();
  r.Add<hydraulic::ServoValve>();
  r.Add<hydraulic::Piston>();
  r.Add<hydraulic::Chamber>();
  r.Add<hydraulic::Accumulator>();
  r.Add<hydraulic::ReliefValve>();
  r.Add<hydraulic::ReliefValveDynamic>();
  r.Add<hydraulic::CheckValve>();
  r.Add<hydraulic::DirectionalValve22>();
  r.Add<hydraulic::FlowControlValve>();
  r.Add<hydraulic::Pump>();
}

}  // namespace hydromech
