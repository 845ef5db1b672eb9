// Circuits with closed-form solutions, end to end: netlist text -> network -> IDA + KLU.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "components/hydraulic/orifice.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::Load;
using testing::OptionsOf;

// A volume charged through a laminar restriction from a pressure source:
// p(t) = P (1 - exp(-t / tau)), tau = R V / beta = V / (G beta).
constexpr const char* kCharge = R"({
  "name": "rc",
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "components": {
    "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
    "r":   {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
  },
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
  "simulation": {"t_end": 0.5, "rtol": 1e-8, "atol": 1e-8, "output_interval": "10 ms", "init": "given"},
  "outputs": [{"name": "p", "var": "vol.a.p"}, "r.a.q"]
})";

TEST(AnalyticCircuits, VolumeChargedThroughLaminarRestriction) {
  const auto net = Load(kCharge);
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double tau = 1e-3 / (1e-11 * 1.8e9);  // 0.0556 s
  ASSERT_EQ(tr.t.size(), 51u);
  double worst = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double exact = 100e5 * (1.0 - std::exp(-tr.t[i] / tau));
    worst = std::max(worst, std::abs(tr[0][i] - exact) / 100e5);
    // The flow through the restriction is G (P - p).
    EXPECT_NEAR(tr[1][i], 1e-11 * (100e5 - tr[0][i]), 1e-9 * 1e-11 * 100e5);
  }
  EXPECT_LT(worst, 1e-5);
}

std::string MassSpring(double damping) {
  return std::string(R"({
  "components": {
    "wall": {"type": "mechanical.Fixed"},
    "k": {"type": "mechanical.Spring", "params": {"c": "4 kN/m"}},
    "d": {"type": "mechanical.Damper", "params": {"d": )") +
         std::to_string(damping) + R"(}},
    "m": {"type": "mechanical.Mass", "params": {"m": "1 kg", "s0": "10 mm"}}
  },
  "connections": [["wall.flange", "k.a", "d.a"], ["k.b", "d.b", "m.flange"]],
  "simulation": {"t_end": 0.5, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
  "outputs": ["m.flange.s", "m.v"]
})";
}

TEST(AnalyticCircuits, UndampedMassSpring) {
  const auto net = Load(MassSpring(0.0));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double w = std::sqrt(4000.0);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    ASSERT_NEAR(tr[0][i], 0.01 * std::cos(w * tr.t[i]), 2e-7) << "t = " << tr.t[i];
    ASSERT_NEAR(tr[1][i], -0.01 * w * std::sin(w * tr.t[i]), 2e-5) << "t = " << tr.t[i];
  }
}

TEST(AnalyticCircuits, DampedMassSpring) {
  const double d = 20.0;  // zeta = d / (2 sqrt(k m)) = 0.158
  const auto net = Load(MassSpring(d));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double w0 = std::sqrt(4000.0), zeta = d / (2.0 * w0), wd = w0 * std::sqrt(1.0 - zeta * zeta);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i];
    const double exact = 0.01 * std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
    ASSERT_NEAR(tr[0][i], exact, 2e-7) << "t = " << t;
  }
}

// Steady orifice flow against the printed form of (3.99).
// "init": "steady" with a start velocity is a steady motion: a 1 t carriage driven at
// 2 m/s by a position-referenced drive (P on the position error to a ramp, D on the speed)
// against a 500 N drag. F(t0, y, y'_0) = 0 with y'_0 the start velocity: no start-up
// transient, the tracking error is the drag over kp, and the motion stays uniform.
constexpr const char* kDriven = R"({
  "components": {
    "m": {"type": "mechanical.Mass", "params": {"m": "1000 kg", "v0": "2 m/s"}},
    "drag": {"type": "mechanical.ForceSource", "params": {"F": "-500 N"}},
    "drive": {"type": "mechanical.ForceSource"},
    "pos": {"type": "sensor.Position"},
    "ref": {"type": "signal.Ramp", "params": {"height": 200, "duration": "100 s", "t_start": "-50 s", "offset": -100}},
    "pid": {"type": "signal.PID", "params": {"kp": 1e4, "kd": 2e4, "Tf": "10 ms"}}
  },
  "connections": [["m.flange", "drag.flange", "drive.flange", "pos.flange"],
                  ["ref.y", "pid.r"], ["pos.s", "pid.m"], ["pid.y", "drive.F_in"]],
  "simulation": {"t_end": "5 s", "rtol": 1e-8, "atol": 1e-8, "output_interval": "0.5 s", "init": "steady"},
  "outputs": ["m.flange.s", "m.v", "pid.y"]
})";

TEST(SteadyMotion, StartVelocityIsHeldWithoutStartUpTransient) {
  const auto net = Load(kDriven);
  const auto tr = testing::Simulate(net, OptionsOf(net));
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(tr[1][i], 2.0, 1e-7) << "t = " << tr.t[i];
    EXPECT_NEAR(tr[2][i], 500.0, 1e-3) << "t = " << tr.t[i];                      // the drive balances the drag
    EXPECT_NEAR(tr[0][i], 2.0 * tr.t[i] - 500.0 / 1e4, 1e-7) << "t = " << tr.t[i];  // ref(t) - F/kp
  }
}

TEST(AnalyticCircuits, SteadyOrificeFlowMatchesEquation399) {
  const auto net = Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "35 bar"}},
      "o": {"type": "hydraulic.Orifice", "params": {"d": "1 mm", "Cd": 0.63, "delta": 0.1}},
      "tank": {"type": "hydraulic.Tank", "params": {"p": "2 bar"}}
    },
    "connections": [["src.a", "o.a"], ["o.b", "tank.a"]],
    "simulation": {"t_end": 0.01, "output_interval": 0.01},
    "outputs": ["o.a.q"]
  })");
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double rho = 876, mu = 46e-6 * 876, dp = 33e5, Dh = 1e-3;
  const double k1 = 1 / (0.1 * 0.1), k2 = 1 / (0.63 * 0.63);
  const double q399 = std::numbers::pi * Dh / (8 * rho * k2) *
                      (-k1 * mu + std::sqrt(mu * mu * k1 * k1 + 8 * k2 * rho * Dh * Dh * dp));
  EXPECT_NEAR(tr[0].front(), q399, 1e-9 * q399);
  EXPECT_NEAR(tr[0].back(), q399, 1e-9 * q399);
}

// A step at t = 0.5 s: the output at 0.5 s is the exact pre-step value and the response starts at 0.5 s.
TEST(Breakpoints, StepInputIsNotSmeared) {
  const auto net = Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "u": {"type": "signal.Step", "params": {"offset": "10 bar", "height": "90 bar", "t_step": 0.5}},
      "src": {"type": "hydraulic.PressureSource"},
      "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}
    },
    "connections": [["u.y", "src.p_in"], ["src.a", "r.a"], ["r.b", "vol.a"]],
    "simulation": {"t_end": 0.6, "rtol": 1e-8, "atol": 1e-8, "output_interval": 0.05},
    "outputs": ["u.y", "vol.a.p"]
  })");
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, OptionsOf(net), &stats);
  const double tau = 1e-3 / (1e-11 * 1.8e9);
  EXPECT_EQ(stats.reinitialisations, 1);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i];
    if (t <= 0.5 + 1e-12) {
      EXPECT_EQ(tr[0][i], 10e5) << "t = " << t;
      EXPECT_NEAR(tr[1][i], 10e5, 1e-6 * 10e5) << "t = " << t;  // at rest: steady start
    } else {
      EXPECT_EQ(tr[0][i], 100e5) << "t = " << t;
      const double exact = 100e5 - 90e5 * std::exp(-(t - 0.5) / tau);
      EXPECT_NEAR(tr[1][i], exact, 1e-5 * 100e5) << "t = " << t;
    }
  }
  ASSERT_NEAR(tr.t[10], 0.5, 1e-12);
}

// The volume charged through the restriction from a source that follows a table of
// pressure steps (hold); output vol.a.p.
std::string TableCharge(const std::string& points, const std::string& simulation) {
  return R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "u": {"type": "signal.Table", "params": {"interpolation": "hold", "points": )" +
         points + R"(}},
      "src": {"type": "hydraulic.PressureSource"},
      "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}
    },
    "connections": [["u.y", "src.p_in"], ["src.a", "r.a"], ["r.b", "vol.a"]],
    "simulation": )" +
         simulation + R"(,
    "outputs": ["vol.a.p"]
  })";
}

// A step late in time: after the restart at 40 000 s IDA's first step (about 3e-12 s
// at rtol 1e-10) is below half the spacing of doubles there (3.6e-12 s), so t + h rounds
// to the breakpoint itself. The inputs take their new values there: the left limit
// belongs to the end of the segment (40 000.25 s, the next step), not to its start, where
// the old value made every error test fail until IDA gave up at h = 1e-21 s.
TEST(Breakpoints, FirstStepBelowTheTimeResolutionTakesTheNewInputs) {
  const auto net = Load(TableCharge(R"([[0, "10 bar"], [40000, "100 bar"], [40000.25, "40 bar"]])",
                                    R"({"t_end": 40000.5, "rtol": 1e-10, "atol": 1e-10, "output_interval": 10000})"));
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, OptionsOf(net), &stats);
  const double tau = 1e-3 / (1e-11 * 1.8e9);
  const double p1 = 100e5 - 90e5 * std::exp(-0.25 / tau);
  EXPECT_EQ(stats.reinitialisations, 2);
  ASSERT_EQ(tr.t.back(), 40000.5);
  EXPECT_NEAR(tr[0].back(), 40e5 + (p1 - 40e5) * std::exp(-0.25 / tau), 1e-7 * 100e5);
}

// Table steps between output times (0.13 s, 0.47 s on a 0.1 s grid) and an end off the
// grid (0.95 s): outputs at 0, 0.1, ..., 0.9 and at t_end, each interpolated from IDA's
// steps and equal to the closed form piecewise, the steps themselves not on any output.
TEST(Outputs, OffTheGridAndBetweenInputSteps) {
  const auto net = Load(TableCharge(R"([[0, "10 bar"], [0.13, "100 bar"], [0.47, "40 bar"]])",
                                    R"({"t_end": 0.95, "rtol": 1e-9, "atol": 1e-9, "output_interval": 0.1})"));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double tau = 1e-3 / (1e-11 * 1.8e9);
  const auto exact = [&](double t) {
    if (t <= 0.13) return 10e5;  // steady start at the first level
    const double p1 = 100e5 - 90e5 * std::exp(-(std::min(t, 0.47) - 0.13) / tau);
    return t <= 0.47 ? p1 : 40e5 + (p1 - 40e5) * std::exp(-(t - 0.47) / tau);
  };
  ASSERT_EQ(tr.t.size(), 11u);
  for (size_t i = 0; i < 10; ++i) EXPECT_NEAR(tr.t[i], 0.1 * static_cast<double>(i), 1e-12);
  EXPECT_EQ(tr.t.back(), 0.95);
  for (size_t i = 0; i < tr.t.size(); ++i) EXPECT_NEAR(tr[0][i], exact(tr.t[i]), 1e-6 * 100e5) << "t = " << tr.t[i];
}

}  // namespace
}  // namespace hydromech
