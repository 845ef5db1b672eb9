// Brake force and torque from the clamping force (thesis 2.3, 2.4).
#include "components/brake/disc.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "component_eval.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::MakeComponent;
using testing::Residual;

TEST(BrakeDisc, Equations23And24TorqueOpposesRotation) {
  const double mu = 0.4, DB = 3.0, wl = 0.3, FC = 75.6e3;
  const auto disc = MakeComponent<brake::Disc>({{{"mu", mu}, {"DB", DB}, {"wl", wl}}, {}, {}});
  const double FB = 2.0 * mu * FC;        // (2.3)
  const double TB = FB * (DB - wl) / 2.0;  // (2.4)
  EXPECT_NEAR(disc.lever() * FC, TB, 1e-9 * TB);
  // Turning in +phi well above w_eps: torque -TB on the flange (through = +TB); reversed likewise.
  EXPECT_NEAR(Residual(disc, {0.0, FC}, {5.0, 0.0})[0], TB, 1e-9 * TB);
  EXPECT_NEAR(Residual(disc, {0.0, FC}, {-5.0, 0.0})[0], -TB, 1e-9 * TB);
  EXPECT_EQ(Residual(disc, {0.0, FC}, {0.0, 0.0})[0], 0.0);
  EXPECT_EQ(Residual(disc, {0.0, -FC}, {5.0, 0.0})[0], 0.0);  // no negative clamping force
}

// N = 4 calipers (count 4) braking a drum inertia: constant deceleration N TB / J.
TEST(BrakeDisc, Equation24DeceleratesAnInertia) {
  const auto net = testing::Load(R"({
    "components": {
      "fc": {"type": "signal.Constant", "params": {"k": 75600}},
      "disc": {"type": "brake.Disc", "count": 4, "params": {"mu": 0.4, "DB": "3 m", "wl": "300 mm"}},
      "drum": {"type": "mechanical.Inertia", "params": {"J": 1e5, "w0": "10 rad/s"}}
    },
    "connections": [["fc.y", "disc.FC"], ["disc.flange", "drum.flange"]],
    "simulation": {"t_end": 1.0, "rtol": 1e-8, "atol": 1e-8, "output_interval": 0.1, "init": "given"},
    "outputs": ["drum.w", "disc.flange.tau"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double TB = 2.0 * 0.4 * 75600 * (3.0 - 0.3) / 2.0;
  ASSERT_EQ(tr.t.size(), 11u);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(tr[0][i], 10.0 - 4.0 * TB / 1e5 * tr.t[i], 1e-6) << "t = " << tr.t[i];
    EXPECT_NEAR(tr[1][i], 4.0 * TB, 1e-6 * TB) << "t = " << tr.t[i];
  }
}

}  // namespace
}  // namespace hydromech
