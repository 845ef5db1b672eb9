// Scenario 3 (figs. 3.43b-c, 4.2): the static characteristic of the brake stand
// from examples/static_characteristic.json. At lift-off the lining carries no
// force, so A p = the spring force alone: the release pressure equals
// F_stack(S_lift)/A = F0/A plus the stiffness share (3.156), and with DIN 2092 edge
// friction (3.135-3.137) it is that value / (1 - wR) on the way up (compressing)
// and / (1 + wR) on the way down.
#include <gtest/gtest.h>

#include <cstdio>

#include "benchmarks/reference/reduced_brake_reference.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

struct Loop {
  double pr, pa;  // release (up) and application (down) pressures [Pa]
};

Loop RunLoop(double wR) {
  const auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/examples/static_characteristic.json",
                                             {{"wR", std::to_string(wR)}}, DefaultRegistry());
  solvers::SimulationOptions opt = testing::OptionsOf(net);
  opt.output_interval = 0.01;
  const auto tr = testing::Simulate(net, opt);
  Loop loop{0.0, 0.0};
  for (size_t i = 1; i < tr.t.size(); ++i) {
    const double f0 = tr[2][i - 1], f1 = tr[2][i];
    const double p = 0.5 * (tr[0][i - 1] + tr[0][i]);
    if (tr.t[i] < 60.0 && f0 > 0.0 && f1 <= 0.0 && loop.pr == 0.0) loop.pr = p;
    if (tr.t[i] > 60.0 && f0 <= 0.0 && f1 > 0.0 && loop.pa == 0.0) loop.pa = p;
  }
  return loop;
}

TEST(StaticCharacteristic, ReleaseAndApplicationPressuresWithDin2092Friction) {
  const Loop plain = RunLoop(0.0);
  const Loop friction = RunLoop(0.04);
  // Without friction the loop closes at the release pressure, above p0 = F0/A = 101.3 bar
  // by the lining's share of the stiffness (3.156).
  // Closed form, from the independent hand-written model (benchmarks/reference): at
  // lift-off the lining is back at zero strain, x = -eps10 tl, so the stack is compressed
  // to s20 + eps10 tl and pr = F_stack(s20 + eps10 tl) / A = 106.7 bar (README, docs).
  const reference::ReferenceParameters rp;
  const reference::ReducedBrakeModel model(rp);
  const reference::Preload pre = model.preload();
  const double pr = model.StackForce(pre.s20 + pre.eps10 * rp.tl) / rp.A;
  std::printf("pr closed form %.3f bar; simulated up %.3f, down %.3f; wR = 0.04: %.3f, %.3f bar\n", pr * 1e-5,
              plain.pr * 1e-5, plain.pa * 1e-5, friction.pr * 1e-5, friction.pa * 1e-5);
  EXPECT_NEAR(pr, 106.7e5, 0.05e5);
  // The ramp moves 0.024 bar per output interval; the pipe lags it by less than 0.05 bar.
  EXPECT_NEAR(plain.pr, pr, 0.05e5);
  EXPECT_NEAR(plain.pa, pr, 0.05e5);
  // With friction the band is F/(1 - wR) up and F/(1 + wR) down: 111.2 and 102.6 bar.
  EXPECT_NEAR(friction.pr, pr / (1.0 - 0.04), 0.05e5);
  EXPECT_NEAR(friction.pa, pr / (1.0 + 0.04), 0.05e5);
}

}  // namespace
}  // namespace hydromech
