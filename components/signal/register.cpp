#include "components/register.hpp"
#include "components/signal/and.hpp"
#include "components/signal/comparator.hpp"
#include "components/signal/constant.hpp"
#include "components/signal/derivative.hpp"
#include "components/signal/gain.hpp"
#include "components/signal/not.hpp"
#include "components/signal/on_delay.hpp"
#include "components/signal/or.hpp"
#include "components/signal/pid.hpp"
#include "components/signal/product.hpp"
#include "components/signal/pulse.hpp"
#include "components/signal/ramp.hpp"
#include "components/signal/rate_limiter.hpp"
#include "components/signal/saturation.hpp"
#include "components/signal/sine.hpp"
#include "components/signal/square.hpp"
#include "components/signal/sr_latch.hpp"
#include "components/signal/step.hpp"
#include "components/signal/sum.hpp"
#include "components/signal/switch.hpp"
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
  r.Add<signal::Derivative>();
  r.Add<signal::RateLimiter>();
  r.Add<signal::Product>();
  r.Add<signal::Comparator>();
  r.Add<signal::Not>();
  r.Add<signal::And>();
  r.Add<signal::Or>();
  r.Add<signal::SRLatch>();
  r.Add<signal::OnDelay>();
  r.Add<signal::Pulse>();
  r.Add<signal::Switch>();
}

}  // namespace hydromech
