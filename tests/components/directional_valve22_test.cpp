// hydraulic.DirectionalValve22 (docs/hydraulic-laws.md; valves 14-17 of
// fig. 2.2): switching times of the first-order and the ramped actuator, normally
// open and normally closed areas, simulated through the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/directional_valve22.hpp"
#include "components/hydraulic/orifice.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::ExpectRejected;
using testing::MakeComponent;
using testing::Residual;

double Q(double dp, double area) { return hydraulic::OrificeFlow(dp, area, 876.0, 876.0 * 46e-6, 0.611, 0.137); }

std::string Switching(const std::string& params) {
  return R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "cmd": {"type": "signal.Table", "params": {"points": [[0, 0], [0.1, 1], [0.2, 0]], "interpolation": "hold"}},
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
      "dv": {"type": "hydraulic.DirectionalValve22", "params": {"A_max": 1e-5, "t_switch": "20 ms")" +
         params + R"(}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["cmd.y", "dv.cmd"], ["src.a", "dv.a"], ["dv.b", "tank.a"]],
    "simulation": {"t_end": 0.3, "rtol": 1e-9, "atol": 1e-9, "output_interval": "1 ms"},
    "outputs": ["dv.s", "dv.a.q"]
  })";
}

TEST(DirectionalValve22, FirstOrderActuatorIs95PercentOpenAtTheSwitchingTime) {
  const auto net = testing::Load(Switching(""));
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i];
    double s = 0.0;  // tau = t_switch / 3
    if (t > 0.1 + 1e-12) s = 1.0 - std::exp(-3.0 * (std::min(t, 0.2) - 0.1) / 0.02);
    if (t > 0.2 + 1e-12) s *= std::exp(-3.0 * (t - 0.2) / 0.02);
    ASSERT_NEAR(tr[0][i], s, 1e-6) << "t = " << t;
  }
  EXPECT_NEAR(tr[0][120], 1.0 - std::exp(-3.0), 1e-6);  // 95 % at t_switch
  // Normally closed: leakage before, full area once switched.
  EXPECT_NEAR(tr[1][50], Q(100e5, 1e-11), 1e-15);
  EXPECT_NEAR(tr[1][199], Q(100e5, 1e-11 + (1e-5 - 1e-11) * 1.0), 1e-6 * Q(100e5, 1e-5));
}

TEST(DirectionalValve22, RampedActuatorStrokesAtConstantSpeed) {
  const auto net = testing::Load(Switching(R"(, "actuator": "ramp", "normally": "open")"));
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // ds/dt = 1/t_switch until within eps = 1 % of the end, then exponential with eps t_switch.
  for (size_t i = 101; i <= 119; ++i) {
    const double t = tr.t[i];
    ASSERT_NEAR(tr[0][i], (t - 0.1) / 0.02, 1e-6) << "t = " << t;
  }
  EXPECT_GT(tr[0][121], 0.999);  // stroked within 1.05 t_switch
  for (size_t i = 201; i <= 219; ++i) ASSERT_NEAR(tr[0][i], 1.0 - (tr.t[i] - 0.2) / 0.02, 1e-6);
  EXPECT_LT(tr[0][221], 1e-3);
  // Normally open: full flow at rest, leakage only while energized.
  EXPECT_NEAR(tr[1][50], Q(100e5, 1e-5), 1e-6 * Q(100e5, 1e-5));
  EXPECT_LT(tr[1][150], 1e-5 * Q(100e5, 1e-5));
  EXPECT_NEAR(tr[1][299], Q(100e5, 1e-5), 1e-6 * Q(100e5, 1e-5));
}

TEST(DirectionalValve22, OverlapDelaysTheOpening) {
  const auto dv = MakeComponent<hydraulic::DirectionalValve22>({{{"A_max", 1e-5}, {"overlap", 0.3}}, {}, {}});
  EXPECT_NEAR(dv.Area(0.29), 1e-11, 1e-20);
  EXPECT_NEAR(dv.Area(0.65), 1e-11 + 0.5 * (1e-5 - 1e-11), 1e-18);
  EXPECT_NEAR(dv.Area(1.0), 1e-5, 1e-18);
  // Without a connected command the constant u decides; s starts where it points.
  const auto on = MakeComponent<hydraulic::DirectionalValve22>({{{"A_max", 1e-5}, {"u", 1.0}}, {}, {}});
  std::vector<double> y(4, std::nan("")), yp(4, 0.0);
  on.StartInto(y.data(), yp.data());
  EXPECT_EQ(y[3], 1.0);
  EXPECT_NEAR(Residual(on, {0.0, 0.0, 0.0, 1.0})[3], 0.0, 1e-15);
}

TEST(DirectionalValve22, ParameterChecks) {
  using hydraulic::DirectionalValve22;
  ExpectRejected<DirectionalValve22>(
      {{{"A_max", 1e-5}}, {{"normally", "half"}}, {}},
      "components.c.params.normally: expected one of \"closed\", \"open\", got \"half\"");
  ExpectRejected<DirectionalValve22>({{{"A_max", 1e-5}}, {{"actuator", "spring"}}, {}},
                                     "components.c.params.actuator: expected one of \"lag\", \"ramp\"");
  ExpectRejected<DirectionalValve22>({{{"A_max", 1e-5}, {"t_switch", 0.0}}, {}, {}},
                                     "components.c.params.t_switch: must be positive");
  ExpectRejected<DirectionalValve22>({{{"q_nom", 1e-4}, {"d", 4e-3}}, {}, {}},
                                     "components.c.params.d: give A_max, or d, or q_nom, not both d and q_nom");
}

}  // namespace
}  // namespace hydromech
