// Samples for the generic component tests (component_samples.hpp): signal components.
#include "component_samples.hpp"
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

namespace hydromech::testing {

SampleMap SignalSamples() {
  using signal::Pid;
  using signal::Sine;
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
  };
}

}  // namespace hydromech::testing
