// The low-order dwell after events ("low_order_after_events", default 20 ms at rtol 1e-4; docs/events.md,
// step 8). In scenario 1 of the reduced brake system the piston reaches the caliper's
// undamped rear stop (10 GN/m, 3.144) at about 7.4 s and rings there at 2.4 kHz. Without
// the dwell, IDA at rtol 1e-4 follows that ringing at BDF order 5 until about 12 s in these
// runs (input steps 13, 14 and 15 ms later than scenario 1): 155 360, 153 295 and 159 736
// steps. With BDF order <= 2 for 20 ms after each event they take 4 000 to 21 000. A step
// count is deterministic: no timing here.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "benchmarks/reference/scenario1.hpp"
#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace hydromech {
namespace {

// IDA's own Newton coefficient, under which IDA follows the stop's ringing at order 5 (the
// dwell's and max_order's case); the default (0.05) keeps it out of the ringing by itself.
constexpr double kIdaNewtonCoefficient = 0.33;

long Steps(double delay, double rtol, double low_order_after_events, double max_order = 5,
           double newton_coefficient = kIdaNewtonCoefficient) {
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(
      std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json",
      {{"u.points", reference::Scenario1PointsJson(delay)}, {"u.interpolation", "\"hold\""}}, DefaultRegistry());
  solvers::SimulationOptions o;
  o.t_end = reference::kScenario1End;
  o.rtol = o.atol = rtol;
  o.output_interval = 0.01;
  o.low_order_after_events = low_order_after_events;
  o.max_order = max_order;
  o.newton_coefficient = newton_coefficient;
  return solvers::Simulate(*net.network, o, [](double, const double*, const double*, const core::Discrete&) {})
      .steps;
}

// Steps summed over the input's steps 13, 14 and 15 ms later than scenario 1: where a run's
// steps fall against the ringing decides much of its cost, so one run is not a measure.
long StepsOverDelays(double low_order_after_events, double newton_coefficient) {
  long sum = 0;
  for (const double delay : {13e-3, 14e-3, 15e-3}) sum += Steps(delay, 1e-4, low_order_after_events, 5, newton_coefficient);
  return sum;
}

// The Newton coefficient (simulation.newton_coefficient): with IDA's 0.33 one Newton iteration
// on a kept Jacobian leaves an error that enters the truncation-error estimate, and IDA
// follows the ringing on the stop at tiny steps; the default 0.05 halves the steps without a
// dwell (docs/performance.md, "Newton's share of the error test").
TEST(Transient, NewtonCoefficientKeepsTheNewtonErrorOutOfTheErrorTest) {
  const double ours = solvers::SimulationOptions{}.newton_coefficient;
  EXPECT_EQ(ours, 0.05);  // the default
  EXPECT_LT(3 * StepsOverDelays(0.0, ours), 2 * StepsOverDelays(0.0, kIdaNewtonCoefficient));
  solvers::SimulationOptions o;
  o.newton_coefficient = 0.0;
  EXPECT_THROW(solvers::Validate(o), core::InputError);
}

TEST(Transient, LowOrderAfterEventsDampsTheRingingOfAnUndampedStop) {
  EXPECT_EQ(solvers::SimulationOptions{}.low_order_after_events, 0.02);  // the default
  for (const double delay : {13e-3, 14e-3, 15e-3}) {
    EXPECT_LT(Steps(delay, 1e-4, 0.02), 40000) << "input steps " << delay * 1e3 << " ms later than scenario 1";
  }
  // Without it IDA follows the ringing (at IDA's Newton coefficient, where it does most).
  EXPECT_LT(2 * StepsOverDelays(0.02, kIdaNewtonCoefficient), StepsOverDelays(0.0, kIdaNewtonCoefficient));
  // With the default coefficient it still pays.
  const double ours = solvers::SimulationOptions{}.newton_coefficient;
  EXPECT_LT(StepsOverDelays(0.02, ours), StepsOverDelays(0.0, ours));
}

// "max_order" caps the BDF order for the whole run: at 2 (A-stable) the ringing on the stop
// is damped without any dwell; a setting outside 1-5 is bad input.
TEST(Transient, MaxOrderCapsTheOrderForTheWholeRun) {
  EXPECT_EQ(solvers::SimulationOptions{}.max_order, 5);
  const long order5 = Steps(13e-3, 1e-4, 0.0);
  EXPECT_LT(3 * Steps(13e-3, 1e-4, 0.0, 2), order5);
  EXPECT_GT(Steps(13e-3, 1e-4, 0.02, 1), 0);  // order 1 with a dwell (which asks for order 2) runs too
  solvers::SimulationOptions o;
  o.max_order = 2.5;
  EXPECT_THROW(solvers::Validate(o), core::InputError);
  o.max_order = 0;
  EXPECT_THROW(solvers::Validate(o), core::InputError);
}

// At tight tolerances the steps resolve the ringing at any order and a long dwell only
// costs steps (6.4 % at rtol 1e-8 with 20 ms on the shifted scenario-1 runs of
// bench_reduced_brake; 0.3 % with 0.2 ms): below rtol 1e-4 it shrinks as sqrt(rtol).
TEST(Transient, LowOrderDwellShrinksWithTheTolerance) {
  solvers::SimulationOptions o;
  for (const auto& [rtol, dwell] : {std::pair{1e-3, 0.02}, {1e-4, 0.02}, {1e-6, 2e-3}, {1e-8, 2e-4}}) {
    o.rtol = rtol;
    EXPECT_NEAR(solvers::LowOrderDwell(o), dwell, 1e-12 * dwell) << "rtol " << rtol;
  }
  o.low_order_after_events = 0.0;
  EXPECT_EQ(solvers::LowOrderDwell(o), 0.0);
}

}  // namespace
}  // namespace hydromech
