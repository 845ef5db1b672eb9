// Ideal sensors: they read without loading the circuit (closed-form responses unchanged).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace hydromech {
namespace {

// The volume charged through a laminar restriction, p = P (1 - exp(-t/tau)), read by
// sensor.Pressure, which takes no flow.
TEST(SensorPressure, ReadsWithoutFlow) {
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
      "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}},
      "s": {"type": "sensor.Pressure"}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a", "s.a"]],
    "simulation": {"t_end": 0.3, "rtol": 1e-8, "atol": 1e-8, "output_interval": "10 ms", "init": "given"},
    "outputs": ["s.p", "vol.a.p", "s.a.q"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double tau = 1e-3 / (1e-11 * 1.8e9);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(tr[0][i], tr[1][i], 1e-9 * 100e5);
    EXPECT_NEAR(tr[0][i], 100e5 * (1.0 - std::exp(-tr.t[i] / tau)), 1e-5 * 100e5);
    EXPECT_EQ(tr[2][i], 0.0);
  }
}

// Mass-spring oscillation read by sensor.Position: s = s0 cos(w t).
TEST(SensorPosition, ReadsWithoutForce) {
  const auto net = testing::Load(R"({
    "components": {
      "wall": {"type": "mechanical.Fixed"},
      "k": {"type": "mechanical.Spring", "params": {"c": "4 kN/m"}},
      "m": {"type": "mechanical.Mass", "params": {"m": "1 kg", "s0": "10 mm"}},
      "s": {"type": "sensor.Position"}},
    "connections": [["wall.flange", "k.a"], ["k.b", "m.flange", "s.flange"]],
    "simulation": {"t_end": 0.3, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["s.s", "m.flange.s"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double w = std::sqrt(4000.0);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(tr[0][i], tr[1][i], 1e-12);
    EXPECT_NEAR(tr[0][i], 0.01 * std::cos(w * tr.t[i]), 2e-7) << "t = " << tr.t[i];
  }
}

// A force F on a mass m pushes, through the force sensor, on a spring c to the wall.
// From rest: x = F/c (1 - cos w t), w = sqrt(c/m); the sensor passes on the spring force
// c x = F (1 - cos w t) (positive: the a side pushes it in +s, compression of the sensor).
TEST(SensorForce, TransmittedForceInSeries) {
  const auto net = testing::Load(R"({
    "components": {
      "F": {"type": "mechanical.ForceSource", "params": {"F": "100 N"}},
      "m": {"type": "mechanical.Mass", "params": {"m": "1 kg", "s0": 0}},
      "fs": {"type": "sensor.Force"},
      "k": {"type": "mechanical.Spring", "params": {"c": "4 kN/m"}},
      "wall": {"type": "mechanical.Fixed"}},
    "connections": [["F.flange", "m.flange", "fs.a"], ["fs.b", "k.b"], ["k.a", "wall.flange"]],
    "simulation": {"t_end": 0.3, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["fs.f", "fs.a.s", "fs.b.s", "fs.a.f", "fs.b.f"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double w = std::sqrt(4000.0);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i];
    EXPECT_NEAR(tr[0][i], 100.0 * (1.0 - std::cos(w * t)), 2e-4) << "t = " << t;
    EXPECT_NEAR(tr[1][i], tr[2][i], 1e-12);  // rigid
    EXPECT_NEAR(tr[1][i], 0.025 * (1.0 - std::cos(w * t)), 1e-7);
    EXPECT_DOUBLE_EQ(tr[3][i], tr[0][i]);     // through(a) = f
    EXPECT_DOUBLE_EQ(tr[4][i], -tr[0][i]);    // through(b) = -f
  }
}

}  // namespace
}  // namespace hydromech
