// Brake force and torque from the clamping force (thesis 2.3, 2.4).
#include "components/brake/disc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

TEST(BrakeDisc, ParameterErrorsNameTheParameter) {
  const auto error = [](const core::GivenValues& v) -> std::string {
    try {
      MakeComponent<brake::Disc>(v);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error({{{"mu", 0.4}, {"DB", 0.3}}, {}, {}}),
            "components.c.params.DB: the disc diameter must exceed the lining width wl");
  EXPECT_EQ(error({{{"mu", 0.4}, {"mu_s", 0.3}, {"DB", 3.0}}, {}, {}}),
            "components.c.params.mu_s: the static friction coefficient must not be below mu");
  EXPECT_EQ(error({{{"mu", 0.4}, {"DB", 3.0}, {"w_eps", 0.0}}, {}, {}}),
            "components.c.params.w_eps: must be positive, got 0 rad/s");
  EXPECT_EQ(error({{{"mu", 0.4}, {"DB", 3.0}, {"k_stick", -1.0}}, {}, {}}),
            "components.c.params.k_stick: must be positive, got -1 N m/rad");
  EXPECT_EQ(error({{{"mu", -0.1}, {"DB", 3.0}}, {}, {}}), "components.c.params.mu: must not be negative, got -0.1");
  EXPECT_EQ(error({{{"mu", 0.4}, {"DB", 3.0}}, {{"model", "coulomb"}}, {}}),
            R"(components.c.params.model: expected one of "stick-slip", "tanh", got "coulomb")");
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

// The holding requirement (thesis 1.2.3): a brake at standstill holds a load torque
// below its static capacity without creep; above it, the drum slips with the kinetic
// friction torque. One caliper pair: TB = 2 mu FC (DB - wl)/2 (2.3, 2.4) = 81.6 kN m.
struct Holding {
  double angle_30 = 0.0, angle_60 = 0.0, w_60 = 0.0, torque_60 = 0.0;
};
Holding HoldLoad(double load_torque, const std::string& extra = "") {
  const auto net = testing::Load(R"({
    "components": {
      "fc": {"type": "signal.Constant", "params": {"k": 75600}},
      "disc": {"type": "brake.Disc", "params": {"mu": 0.4, "DB": "3 m", "wl": "300 mm")" + extra + R"(}},
      "drum": {"type": "mechanical.Inertia", "params": {"J": 2e4}},
      "load": {"type": "mechanical.TorqueSource", "params": {"tau": )" + std::to_string(load_torque) + R"(}}
    },
    "connections": [["fc.y", "disc.FC"], ["disc.flange", "drum.flange", "load.flange"]],
    "simulation": {"t_end": 60, "rtol": 1e-6, "atol": 1e-8, "output_interval": 0.5, "init": "given"},
    "outputs": ["drum.flange.phi", "drum.w", "disc.flange.tau"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  Holding h;
  h.angle_30 = tr[0][60];  // t = 30 s
  h.angle_60 = tr[0].back();
  h.w_60 = tr[1].back();
  h.torque_60 = tr[2].back();
  return h;
}

TEST(BrakeDisc, StickSlipHoldsALoadBelowTheStaticCapacityWithoutDrift) {
  const double TB = 2.0 * 0.4 * 75600 * (3.0 - 0.3) / 2.0;
  // Half the capacity (the stuck contact's first overshoot stays below it): stuck from the
  // start, the elastic deflection 0.5 TB / k_stick and no drift over 60 s.
  const Holding h = HoldLoad(0.5 * TB);
  EXPECT_NEAR(h.angle_60, 0.5 * TB / 1e9, 1e-6 * 0.5 * TB / 1e9);
  EXPECT_NEAR(h.angle_60, h.angle_30, 1e-12);
  EXPECT_NEAR(h.w_60, 0.0, 1e-12);
  EXPECT_NEAR(h.torque_60, 0.5 * TB, 1e-6 * TB);  // the friction torque balances the load
}

TEST(BrakeDisc, StickSlipSlipsWithTheKineticTorqueAboveTheStaticCapacity) {
  const double TB = 2.0 * 0.4 * 75600 * (3.0 - 0.3) / 2.0, J = 2e4;
  // mu_s = 0.45: capacity 1.125 TB; a load of 1.2 TB breaks away, then accelerates with
  // (1.2 TB - TB)/J against the kinetic torque TB.
  const Holding h = HoldLoad(-1.2 * TB, R"(, "mu_s": 0.45)");
  EXPECT_NEAR(h.torque_60, -TB, 1e-9 * TB);
  EXPECT_NEAR(h.w_60, -0.2 * TB / J * 60.0, 1e-3 * 0.2 * TB / J * 60.0);
}

TEST(BrakeDisc, TanhModelCreepsUnderALoadItCannotTrulyHold) {
  const double TB = 2.0 * 0.4 * 75600 * (3.0 - 0.3) / 2.0;
  const Holding h = HoldLoad(0.9 * TB, R"(, "model": "tanh")");
  // The regularised law only holds by slipping: w = w_eps atanh(0.9) = 1.47e-3 rad/s.
  EXPECT_NEAR(h.w_60, 1e-3 * std::atanh(0.9), 1e-2 * 1e-3 * std::atanh(0.9));
  EXPECT_GT(h.angle_60 - h.angle_30, 0.04);  // 30 s at 1.47e-3 rad/s
}

}  // namespace
}  // namespace hydromech
