#include "components/register.hpp"
#include "components/signal/constant.hpp"
#include "components/signal/gain.hpp"
#include "components/signal/pid.hpp"
#include "components/signal/ramp.hpp"
#include "components/signal/saturation.hpp"
#include "components/signal/sine.hpp"
#include "components/signal/square.hpp"
#include "components/signal/step.hpp"
#include "components/signal/sum.hpp"
#include "components/signal/table.hpp"
#include "components/signal/triangle.hpp"

namespace hydromech {

void RegisterSignal(core::Registry& r) {
  r.Add<signal::Constant>();
  r.Add<signal::Step>();
  r.Add<signal::Table>();
  r.Add<signal::Sine>();
  r.Add<signal::Square>();
  r.Add<signal::Triangle>();
  r.Add<signal::Ramp>();
  r.Add<signal::Gain>();
  r.Add<signal::Sum>();
  r.Add<signal::Saturation>();
  r.Add<signal::Pid>();
}

}  // namespace hydromech
