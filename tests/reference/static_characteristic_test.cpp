// Scenario 3 (figs. 3.43b-c, 4.2): the static characteristic of the brake stand
// from examples/static_characteristic.json. At lift-off the lining carries no
// force, so A p = the spring force alone: the release pressure equals
// F_stack(S_lift)/A = F0/A plus the stiffness share (3.156), and with DIN 2092 edge
// friction (3.135-3.137) it is that value / (1 - wR) on the way up (compressing)
// and / (1 + wR) on the way down.
#include <gtest/gtest.h>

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
  // Without friction the loop closes; the release pressure is above p0 = F0/A = 101.3 bar
  // by the lining's share of the stiffness (3.156).
  EXPECT_NEAR(plain.pr, plain.pa, 0.1e5);
  EXPECT_GT(plain.pr, 75.6e3 / 74.6e-4);
  EXPECT_LT(plain.pr, 115e5);
  // With friction the band is F/(1 - wR) up and F/(1 + wR) down (0.2 bar: output resolution).
  EXPECT_NEAR(friction.pr, plain.pr / (1.0 - 0.04), 0.2e5);
  EXPECT_NEAR(friction.pa, plain.pa / (1.0 + 0.04), 0.2e5);
}

}  // namespace
}  // namespace hydromech
