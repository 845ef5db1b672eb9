// hydraulic.Pump (thesis 2.1: pressure-compensated variable-displacement pump as a
// flow source): the compensator characteristic against a load orifice, the
// deadhead pressure with drain leakage, and the first-order swash-plate response.
#include "components/hydraulic/pump.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/orifice.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::ExpectRejected;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double Q(double dp, double area) { return hydraulic::OrificeFlow(dp, area, 876.0, 876.0 * 46e-6, 0.611, 0.137); }

constexpr double kQmax = 40.0 / 60000.0, kPset = 150e5, kBand = 10e5;

// The linear compensator (f = 0): eps = clamp((p_set - p) / band, 0, 1).
double PumpFlow(double p, double g_leak) {
  const double eps = std::clamp((kPset - p) / kBand, 0.0, 1.0);
  return kQmax * eps - g_leak * p;
}

std::string Circuit(const std::string& load, const std::string& pump_extra = "") {
  return R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "pump": {"type": "hydraulic.Pump",
               "params": {"q_max": "40 l/min", "p_set": "150 bar", "p_band": "10 bar", "f": 0)" + pump_extra + R"(}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "0.2 L", "p0": "100 bar"}},
      "load": )" + load + R"(,
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["pump.p", "vol.a", "load.a"], ["pump.t", "load.b", "tank.a"]],
    "simulation": {"t_end": 0.5, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms"},
    "outputs": ["vol.a.p", "load.a.q", "pump.eps"]
  })";
}

TEST(Pump, CompensatorCharacteristicAgainstALoadOrifice) {
  const double g = (1.0 - 0.98) * kQmax / kPset;  // default drain leakage
  for (double area : {2e-5, 4e-6, 2e-6, 1e-6, 1e-7}) {
    const auto net = testing::Load(Circuit(R"({"type": "hydraulic.Orifice", "params": {"A": )" +
                                           Num(area) + "}}"));
    const auto tr = testing::Simulate(net, testing::OptionsOf(net));
    const double p = tr[0][0], q = tr[1][0];
    // Closed form: the pressure where the pump's flow equals the orifice flow.
    double lo = 0.0, hi = kPset;
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      (PumpFlow(m, g) > Q(m, area) ? lo : hi) = m;
    }
    EXPECT_NEAR(p, lo, 1.0) << area;
    EXPECT_NEAR(q, PumpFlow(p, g), 1e-9 * kQmax) << area;
    if (p < kPset - kBand) {  // full displacement below the band
      EXPECT_NEAR(tr[2][0], 1.0, 1e-9);
    }
  }
}

TEST(Pump, DeadheadPressureWithDrainLeakage) {
  // Closed outlet: q_max (p_set - p)/band = G p  ->  p = q_max p_set / (q_max + G band).
  const double g = 1e-12;
  const auto net = testing::Load(Circuit(R"({"type": "hydraulic.Orifice", "params": {"A": 1e-14}})",
                                         R"(, "G_leak": 1e-12)"));
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double leak_load = Q(tr[0][0], 1e-14);
  const double p_expected = (kQmax * kPset / kBand - leak_load) / (kQmax / kBand + g);
  EXPECT_NEAR(tr[0][0], p_expected, 10.0);
  EXPECT_LT(kPset - tr[0][0], 0.03 * kBand);  // G band / q_max = 1.5e-3 of p_set below it
}

// f = 0 (every test here): the compensator's clamp is exact and its ends are events. A
// pump charging a closed volume from 100 bar leaves full flow at p_set - p_band (an event)
// and settles at the deadhead pressure of the linear law.
TEST(Pump, ExactCompensatorLeavesFullFlowByAnEvent) {
  const double g = 1e-12;
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "pump": {"type": "hydraulic.Pump",
               "params": {"q_max": "40 l/min", "p_set": "150 bar", "p_band": "10 bar", "f": 0, "G_leak": 1e-12}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "0.2 L", "p0": "100 bar"}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["pump.p", "vol.a"], ["pump.t", "tank.a"]],
    "simulation": {"t_end": 0.5, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["vol.a.p", "pump.eps"]
  })");
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, testing::OptionsOf(net), &stats);
  EXPECT_GE(stats.events, 1);
  EXPECT_NEAR(tr[1][0], 1.0, 1e-12);  // full displacement below the band (in regulation after 0.7 ms)
  EXPECT_NEAR(tr[0].back(), kQmax * kPset / kBand / (kQmax / kBand + g), 10.0);
}

TEST(Pump, SwashPlateFollowsAFirstOrderLag) {
  // Outlet held at p_set - band/2 by a source: eps_ss = 0.5; from eps0 = 1,
  // eps(t) = 0.5 + 0.5 exp(-t/tau) and the delivered flow q_max eps - G p.
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "pump": {"type": "hydraulic.Pump", "params": {"q_max": "40 l/min", "p_set": "150 bar", "p_band": "10 bar",
                                                    "f": 0, "tau": "30 ms", "eps0": 1}},
      "sys": {"type": "hydraulic.PressureSource", "params": {"p": "145 bar"}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["pump.p", "sys.a"], ["pump.t", "tank.a"]],
    "simulation": {"t_end": 0.2, "rtol": 1e-9, "atol": 1e-9, "output_interval": "1 ms", "init": "given"},
    "outputs": ["pump.eps", "sys.q"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double g = 0.02 * kQmax / kPset;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double eps = 0.5 + 0.5 * std::exp(-tr.t[i] / 0.03);
    ASSERT_NEAR(tr[0][i], eps, 1e-6) << tr.t[i];
    ASSERT_NEAR(-tr[1][i], kQmax * eps - g * 145e5, 1e-6 * kQmax) << tr.t[i];
  }
}

TEST(Pump, SpeedInputScalesTheDisplacementFlow) {
  // A stopping drive: n ramps from 1 to 0 over 0.1 s; q = q_max n eps - G p.
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "n": {"type": "signal.Ramp", "params": {"offset": 1, "height": -1, "t_start": 0.1, "duration": 0.1}},
      "pump": {"type": "hydraulic.Pump", "params": {"q_max": "40 l/min", "p_set": "150 bar"}},
      "sys": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["n.y", "pump.speed"], ["pump.p", "sys.a"], ["pump.t", "tank.a"]],
    "simulation": {"t_end": 0.3, "rtol": 1e-9, "atol": 1e-9, "output_interval": "10 ms"},
    "outputs": ["n.y", "sys.q"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double g = 0.02 * kQmax / kPset;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    ASSERT_NEAR(-tr[1][i], kQmax * tr[0][i] - g * 100e5, 1e-9 * kQmax) << tr.t[i];
  }
  EXPECT_NEAR(tr[0][15], 0.5, 1e-12);
  EXPECT_NEAR(-tr[1].back(), -g * 100e5, 1e-12);  // stopped: only the leakage flows back
}

TEST(Pump, ParameterChecks) {
  using hydraulic::Pump;
  ExpectRejected<Pump>({{{"q_max", kQmax}, {"p_set", 5e5}, {"p_band", 10e5}}, {}, {}},
                       "components.c.params.p_band: must not exceed p_set");
  ExpectRejected<Pump>({{{"q_max", 0.0}, {"p_set", kPset}}, {}, {}}, "components.c.params.q_max: must be positive");
  ExpectRejected<Pump>({{{"q_max", kQmax}, {"p_set", kPset}, {"G_leak", -1e-12}}, {}, {}},
                       "components.c.params.G_leak: must not be negative");
  ExpectRejected<Pump>({{{"q_max", kQmax}, {"p_set", kPset}, {"eta_v", 1.1}}, {}, {}},
                       "components.c.params.eta_v: must lie in [0, 1], got 1.1");
}

}  // namespace
}  // namespace hydromech
