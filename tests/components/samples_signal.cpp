// Samples for the generic component tests (component_samples.hpp): signal components.
#include "component_samples.hpp"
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

namespace hydromech::testing {

SampleMap SignalSamples() {
  using signal::Comparator;
  using signal::OnDelay;
  using signal::Pid;
  using signal::Pulse;
  using signal::Sine;
  using signal::SRLatch;
  return {
      Samples<signal::Constant>({Sample().Set(signal::Constant::kK, 2.0)}),
      Samples<signal::Step>({Sample().Set(signal::Step::kTStep, 0.5)}),
      Samples<signal::Table>({Sample()
                                  .Set(signal::Table::kInterpolation, "linear")
                                  .Set(signal::Table::kPoints, {{0.0, 1.0}, {1.0, 2.0}})}),
      Samples<Sine>({Sample()
                         .Set(Sine::kFrequency, 2.0)
                         .Set(Sine::kAmplitude, 3.0)
                         .Set(Sine::kPhase, 0.3)
                         .Set(Sine::kOffset, 1.0)}),
      Samples<signal::Square>({Sample().Set(signal::Square::kFrequency, 1.0).Set(signal::Square::kDuty, 0.3)}),
      Samples<signal::Triangle>({Sample().Set(signal::Triangle::kFrequency, 1.5).Set(signal::Triangle::kTStart, 0.2)}),
      Samples<signal::Ramp>({Sample().Set(signal::Ramp::kDuration, 1.0).Set(signal::Ramp::kHeight, 2.0)}),
      Samples<signal::Gain>({Sample().Set(signal::Gain::kK, 2.5)}),
      Samples<signal::Sum>({Sample().Set(signal::Sum::kSigns, "+-"), Sample().Set(signal::Sum::kSigns, "+-+-")}),
      Samples<signal::Saturation>(
          {Sample().Set(signal::Saturation::kLowerLimit, -1.0).Set(signal::Saturation::kUpperLimit, 1.0)}),
      Samples<Pid>({Sample()
                        .Set(Pid::kKp, 2.0)
                        .Set(Pid::kKi, 1.0)
                        .Set(Pid::kKd, 0.1)
                        .Set(Pid::kTf, 0.01)
                        .Set(Pid::kYMin, -1.0)
                        .Set(Pid::kYMax, 1.0),
                    Sample().Set(Pid::kKp, 1.0).Set(Pid::kI0, 0.5)}),
      Samples<signal::Derivative>({Sample().Set(signal::Derivative::kT, 0.03).Set(signal::Derivative::kK, 2.0)}),
      Samples<signal::RateLimiter>({Sample()
                                        .Set(signal::RateLimiter::kRate, 2.0)
                                        .Set(signal::RateLimiter::kFallingRate, 4.0)
                                        .Set(signal::RateLimiter::kTau, 0.5)}),  // the band [-2, 1] of u - x
      Samples<signal::Product>({Sample()}),
      Samples<Comparator>({Sample().Set(Comparator::kOn, 1.0).Set(Comparator::kOff, -0.5),
                           Sample()
                               .Set(Comparator::kThreshold, 0.2)
                               .Set(Comparator::kHysteresis, 0.4)
                               .Set(Comparator::kInvert, 1)}),
      Samples<signal::Not>({Sample()}),
      Samples<signal::And>({Sample()}),
      Samples<signal::Or>({Sample().Set(signal::Or::kThreshold, 0.2)}),
      Samples<SRLatch>({Sample(), Sample().Set(SRLatch::kY0, 1)}),
      // Timers: the state's three values, the start time before and after t - T.
      Samples<OnDelay>({Sample()
                            .Set(OnDelay::kT, 0.5)
                            .Modes(OnDelay::kState, {0.0, 1.0, 2.0, kNaN})
                            .Modes(OnDelay::kStart, {0.0, 1.0})
                            .Unguarded(OnDelay::kStart)}),
      Samples<Pulse>({Sample()
                          .Set(Pulse::kT, 0.5)
                          .Modes(Pulse::kState, {0.0, 1.0, 2.0, kNaN})
                          .Modes(Pulse::kStart, {0.0, 1.0})
                          .Unguarded(Pulse::kStart)}),
      Samples<signal::Switch>({Sample()}),
  };
}

}  // namespace hydromech::testing
