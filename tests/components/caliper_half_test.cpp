// The caliper half (thesis 3.144-3.159) and the brake stand of 2N halves
// (3.161-3.167), end to end: netlist -> network -> steady state / IDA.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::Load;
using testing::OptionsOf;

constexpr double kBar = 1e5;

// The linear model of section 3.4.4 built from elements: the lining as a BrakeLining with
// E0 = Emax (a linear spring k1 that loses contact), the disc springs as a linear Spring k2,
// the rear stop as a HardStop k3. L = 5 mm so that the lining lifts off (x10 = F0/k1 = 2.67 mm)
// before the piston reaches the stop.
constexpr const char* kLinearCaliper = R"j({
  "parameters": {"A": "74.6 cm^2", "F0": "80 kN", "k1": "30 MN/m", "k2": "5 MN/m", "k3": "10 GN/m", "L": "5 mm",
                 "wl": "300 mm", "hl": "202.5 mm", "tl": "25 mm"},
  "components": {
    "src": {"type": "hydraulic.PressureSource", "params": {"p": 0}},
    "piston": {"type": "hydraulic.Piston", "params": {"A": "A", "direction": -1}},
    "shoe": {"type": "mechanical.Mass", "params": {"m": "43 kg", "s0": 0}},
    "lining": {"type": "mechanical.BrakeLining",
               "params": {"E0": "k1*tl/(wl*hl)", "Emax": "k1*tl/(wl*hl)", "wl": "wl", "hl": "hl", "tl": "tl",
                          "F_pre": "F0"}},
    "disc": {"type": "mechanical.Fixed"},
    "springs": {"type": "mechanical.Spring", "params": {"c": "k2", "s_rel0": "F0/k2"}},
    "housing": {"type": "mechanical.Fixed"},
    "stop": {"type": "mechanical.HardStop", "params": {"K": "k3", "s_stop": "-L", "side": -1}}
  },
  "connections": [["src.a", "piston.a"], ["piston.flange", "shoe.flange", "lining.a", "springs.b", "stop.flange"],
                  ["lining.b", "disc.flange"], ["springs.a", "housing.flange"]],
  "simulation": {"t_end": 1e-3, "output_interval": 1e-3, "init": "steady", "rtol": 1e-10, "atol": 1e-10},
  "outputs": ["shoe.flange.s", "lining.F"]
})j";

struct Static {
  double x, FC;
};

Static SteadyAt(const std::string& netlist, double p, const std::string& source = "src") {
  const auto net = Load(netlist, {{source + ".p", std::to_string(p)}});
  const auto tr = testing::Simulate(net, OptionsOf(net));
  return {tr[0].front(), tr[1].front()};
}

TEST(CaliperHalf, Equation3156LinearStaticCharacteristic) {
  const double A = 74.6e-4, F0 = 80e3, k1 = 30e6, k2 = 5e6, k3 = 10e9, L = 5e-3;
  const double p0 = F0 / A;
  const double pr = p0 * (1.0 + k2 / k1);  // release pressure (3.152)
  const double pf = p0 + k2 * L / A;        // full release (erratum 3)
  EXPECT_NEAR(pr, 125.11e5, 0.01e5);
  EXPECT_NEAR(pf, 140.75e5, 0.01e5);
  const auto x3156 = [&](double p) {
    if (p <= pr) return -A / (k1 + k2) * p;
    if (p <= pf) return -A / k2 * (p - p0);
    return -A / (k2 + k3) * (p - p0 + k3 * L / A);
  };
  for (double p : {0.0, 50e5, 100e5, 125e5, pr, 126e5, 135e5, pf, 141e5, 160e5, 210e5}) {
    const Static s = SteadyAt(kLinearCaliper, p);
    EXPECT_NEAR(s.x, x3156(p), 1e-9) << "p = " << p / kBar << " bar";
    EXPECT_NEAR(s.FC, std::max(0.0, F0 + k1 * x3156(p)), 1e-2) << "p = " << p / kBar << " bar";
  }
  EXPECT_NEAR(x3156(pr), -F0 / k1, 1e-12);  // the lining lifts off at x = -x10
  EXPECT_NEAR(x3156(pf), -L, 1e-12);
}

// caliper_half.json with the nonlinear lining and disc springs of tables 4.2-4.4.
std::string Half(double p_bar) {
  return R"j({
    "subcircuits": {"brake.CaliperHalf": "netlists/library/caliper_half.json"},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": ")j" +
         std::to_string(p_bar) + R"j( bar"}},
      "half": {"type": "brake.CaliperHalf"}
    },
    "connections": [["src.a", "half.p"]],
    "simulation": {"t_end": 1e-3, "output_interval": 1e-3, "init": "steady", "rtol": 1e-10, "atol": 1e-10},
    "outputs": ["half.flange.s", "half.FC", "half.springs.b.f", "half.stop.flange.f"]
  })j";
}

TEST(CaliperHalf, Equation3159PreloadGivesF0AtZeroPressure) {
  const auto net = Load(Half(0.0));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  EXPECT_NEAR(tr[0].front(), 0.0, 1e-12);      // x(0) = 0
  EXPECT_NEAR(tr[1].front(), 75.6e3, 1e-6);    // clamping force F0 (table 4.2)
  EXPECT_NEAR(-tr[2].front(), 75.6e3, 1e-6);   // the springs push the shoe (+x) with F0
  EXPECT_EQ(tr[3].front(), 0.0);               // off the rear stop
}

// The exposed clamping force drives a brake.Disc: two applied halves (one caliper) hold F0,
// so the drum decelerates at TB/J with TB = 2 mu F0 (DB - wl)/2 (2.3, 2.4).
TEST(CaliperHalf, Equations23And24ClampingForceBrakesADrum) {
  const auto net = Load(R"j({
    "subcircuits": {"brake.CaliperHalf": "netlists/library/caliper_half.json"},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": 0}},
      "half": {"type": "brake.CaliperHalf", "count": 2},
      "disc": {"type": "brake.Disc", "params": {"mu": 0.4, "DB": "3 m"}},
      "drum": {"type": "mechanical.Inertia", "params": {"J": 1e5, "w0": "5 rad/s"}}
    },
    "connections": [["src.a", "half.p"], ["half.FC", "disc.FC"], ["disc.flange", "drum.flange"]],
    "simulation": {"t_end": 0.5, "output_interval": 0.1, "init": "given", "rtol": 1e-8, "atol": 1e-8},
    "outputs": ["drum.w", "half.FC"]
  })j");
  const auto tr = testing::Simulate(net, OptionsOf(net));
  const double TB = 2.0 * 0.4 * 75.6e3 * (3.0 - 0.3) / 2.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_NEAR(tr[1][i], 75.6e3, 1e-3) << "t = " << tr.t[i];
    EXPECT_NEAR(tr[0][i], 5.0 - TB / 1e5 * tr.t[i], 1e-6) << "t = " << tr.t[i];
  }
}

TEST(CaliperHalf, Equation3157NonlinearReleaseSequence) {
  // Applied: the clamping force falls with the pressure; released past the stop at 145 bar.
  double last = 75.6e3;
  for (double p : {30.0, 60.0, 90.0}) {
    const auto net = Load(Half(p));
    const auto tr = testing::Simulate(net, OptionsOf(net));
    EXPECT_LT(tr[1].front(), last) << p << " bar";
    EXPECT_GT(tr[1].front(), 0.0) << p << " bar";
    // Force balance (3.157): -p A - F1 + F2 = 0 off the stop.
    EXPECT_NEAR(-p * kBar * 74.6e-4 - tr[1].front() - tr[2].front(), 0.0, 1e-4) << p << " bar";
    last = tr[1].front();
  }
  const auto net = Load(Half(145.0));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  EXPECT_EQ(tr[1].front(), 0.0);                     // lining free
  EXPECT_LT(tr[0].front(), -2.0e-3);                 // on the rear stop at -L ...
  EXPECT_GT(tr[0].front(), -2.0e-3 - 1e-5);          // ... penetrating it by micrometres (K = 10 GN/m)
}

// Brake stand (3.161-3.166): a supply charges V0 through a laminar restriction, 2N = 8 halves.
std::string Stand(bool lumped) {
  std::string halves, ports;
  const std::string shoe = std::string(lumped ? "h" : "h1") + ".flange.s";
  if (lumped) {
    halves = R"j("h": {"type": "brake.CaliperHalf", "count": 8})j";
    ports = R"j(, "h.p")j";
  } else {
    for (int i = 1; i <= 8; ++i) {
      halves += std::string(i > 1 ? ", " : "") + "\"h" + std::to_string(i) + R"j(": {"type": "brake.CaliperHalf"})j";
      ports += ", \"h" + std::to_string(i) + ".p\"";
    }
  }
  return R"j({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "R": 0.005}},
    "subcircuits": {"brake.CaliperHalf": "netlists/library/caliper_half.json"},
    "components": {
      "supply": {"type": "hydraulic.PressureSource", "params": {"p": "145 bar"}},
      "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 3e-11}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "4.44 L", "p0": 0}},
      )j" + halves + R"j(
    },
    "connections": [["supply.a", "r.a"], ["r.b", "vol.a")j" + ports + R"j(]],
    "simulation": {"t_end": 2.0, "output_interval": 0.01, "init": "given", "rtol": 1e-8, "atol": 1e-8},
    "outputs": ["vol.a.p", "der(vol.a.p)", "r.a.q", ")j" + shoe + R"j(", "der()j" + shoe + R"j()"]
  })j";
}

TEST(BrakeStand, EightHalvesEqualOneHalfWithCount8) {
  const auto separate = Load(Stand(false));
  const auto lumped = Load(Stand(true));
  EXPECT_GT(separate.network->size(), lumped.network->size());
  const auto a = testing::Simulate(separate, OptionsOf(separate));
  const auto b = testing::Simulate(lumped, OptionsOf(lumped));
  ASSERT_EQ(a.t.size(), b.t.size());
  double worst_p = 0.0, worst_x = 0.0;
  for (size_t i = 0; i < a.t.size(); ++i) {
    worst_p = std::max(worst_p, std::abs(a[0][i] - b[0][i]));
    worst_x = std::max(worst_x, std::abs(a[3][i] - b[3][i]));
  }
  std::printf("8 halves vs count 8: max |dp| = %.3g Pa, max |dx| = %.3g m; p(2 s) = %.3f bar, x(2 s) = %.4f mm\n",
              worst_p, worst_x, b[0].back() / kBar, b[3].back() * 1e3);
  EXPECT_LT(worst_p, 1e-5 * 145 * kBar);
  EXPECT_LT(worst_x, 1e-5 * 2e-3);
  // The release has happened: the shoes are on the rear stop and the pressure is near the supply.
  EXPECT_LT(b[3].back(), -2.0e-3 + 1e-6);
  EXPECT_GT(b[0].back(), 140 * kBar);
}

// Volume V0 + Chamber(V_dead = 0, count 2N) is the pressure equation of the reduced model:
//   x3' = beta_e(x3)/(V0 - 2N A x4) (Q + 2N A x5)  (3.167c)
TEST(BrakeStand, Equation3167cPressureEquationOfTheReducedModel) {
  const auto net = Load(Stand(true));
  const auto tr = testing::Simulate(net, OptionsOf(net));
  core::Fluid oil;
  oil.R = 0.005;
  const double V0 = 4.44e-3, twoNA = 8 * 74.6e-4;
  double worst = 0.0;
  for (size_t i = 1; i < tr.t.size(); ++i) {
    const double p = tr[0][i], Q = tr[2][i], x = tr[3][i], v = tr[4][i];
    const double reduced = oil.EffectiveBulkModulus(p) / (V0 - twoNA * x) * (Q + twoNA * v);
    worst = std::max(worst, std::abs(tr[1][i] - reduced) / (std::abs(tr[1][i]) + 1e2 * kBar));
  }
  std::printf("(3.167c) against the stand's dp/dt: worst relative difference %.3g\n", worst);
  // The derivative outputs are IDA's interpolated y' (order-k accurate), not the solved ones.
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace hydromech
