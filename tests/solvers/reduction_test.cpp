// The reduction (core/reduction.cpp, on by default): constants and dangling algebraic
// unknowns removed before integration give the same trajectories and outputs,
// including the through values and reactions that were removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.hpp"

namespace hydromech {
namespace {

TEST(Reduction, ReducedBrakeSystemSameTrajectoryWithFewerUnknowns) {
  auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json", {},
                                       DefaultRegistry());
  net.outputs.push_back({"q_supply", "supply.a.q", 1.0});
  net.probes.push_back(net.network->FindProbe("supply.a.q"));
  net.outputs.push_back({"f_housing", "stand.housing.f", 1.0});
  net.probes.push_back(net.network->FindProbe("stand.housing.f"));
  solvers::SimulationOptions opt = testing::OptionsOf(net);
  opt.t_end = 4.0;
  opt.output_interval = 0.05;
  opt.rtol = opt.atol = 1e-9;  // both integrate the same equations: they agree to the tolerance
  const auto [full, reduced, full_stats, reduced_stats] = testing::SimulateWholeAndReduced(net, opt);
  EXPECT_EQ(full_stats.unknowns, 17);
  EXPECT_EQ(reduced_stats.unknowns, 8);
  EXPECT_EQ(reduced_stats.eliminated, 9);
  ASSERT_EQ(reduced_stats.settled.size(), 9u);  // what `hydromech run --reduce` lists
  EXPECT_NE(std::find(reduced_stats.settled.begin(), reduced_stats.settled.end(), "supply.q (dangling)"),
            reduced_stats.settled.end());
  EXPECT_NE(std::find(reduced_stats.settled.begin(), reduced_stats.settled.end(), "tank.a.p (constant)"),
            reduced_stats.settled.end());
  ASSERT_EQ(full.t.size(), reduced.t.size());
  const size_t cols = net.outputs.size();
  for (size_t i = 0; i < full.t.size(); ++i) {
    for (size_t k = 0; k < cols; ++k) {
      const double scale = 2e-6 * std::abs(full[k][i]) + (net.outputs[k].name == "p_brake" ? 2.0 : 1e-12);
      EXPECT_NEAR(reduced[k][i], full[k][i], scale) << net.outputs[k].name << " at t = " << full.t[i];
    }
  }
  // The removed supply flow is the valve's P flow, and the housing carries the spring force.
  EXPECT_GT(std::abs(reduced[cols - 2].back()), 0.0);
  EXPECT_GT(reduced[cols - 1][0], 70e3);  // per half: the reaction is not multiplied
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// Before events, IDA's step collapsed at the lining's lift-off (t = 3.03 s) at
// rtol = atol = 5e-9, and with the reduction at atol 1e-8 (docs/performance.md):
// both now pass the lift-off and agree.
TEST(Reduction, TightTolerancesPassTheLiningLiftOff) {
  auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json", {},
                                       DefaultRegistry());
  solvers::SimulationOptions opt = testing::OptionsOf(net);
  opt.t_end = 3.3;
  opt.output_interval = 0.1;
  opt.rtol = opt.atol = 5e-9;
  opt.reduce = false;
  solvers::SolverStats tight_stats, reduced_stats;
  const auto tight = testing::Simulate(net, opt, &tight_stats);
  opt.rtol = opt.atol = 1e-8;
  opt.reduce = true;
  const auto reduced = testing::Simulate(net, opt, &reduced_stats);
  EXPECT_GE(tight_stats.events, 1);  // the lift-off is an event
  ASSERT_EQ(tight.t.size(), reduced.t.size());
  EXPECT_NEAR(tight[1].back(), reduced[1].back(), 20.0);  // p_brake [Pa]: 0.0002 bar of 107 bar
  EXPECT_NEAR(tight[2].back(), reduced[2].back(), 1e-8);  // x_piston [m]
  EXPECT_LT(tight[2].back(), -1e-5);                       // the shoe has left the disc
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// A fixed flange under a damper: its position is differential (the damper reads its
// velocity) and fixed by the flange's own equation, so it is a constant whose y' is 0.
// Integrated, it was a position constraint on a differential unknown: dF/d(y'_d, y_a)
// singular, which the consistent initialisation's exact Newton cannot factor.
TEST(Reduction, FixedFlangeUnderADamperIsAConstant) {
  const auto net = testing::Load(R"({
    "components": {
      "ground": {"type": "mechanical.Fixed", "params": {"s0": "2 mm"}},
      "d": {"type": "mechanical.Damper", "params": {"d": "1000 N s/m"}},
      "m": {"type": "mechanical.Mass", "params": {"m": "2 kg", "s0": "2 mm"}},
      "push": {"type": "mechanical.ForceSource", "params": {"F": "10 N"}}
    },
    "connections": [["ground.flange", "d.a"], ["d.b", "m.flange", "push.flange"]],
    "simulation": {"t_end": 0.02, "output_interval": "1 ms", "init": "given", "rtol": 1e-9, "atol": 1e-9},
    "outputs": ["m.flange.s", "m.v", "d.a.f"]
  })");
  const auto [whole, reduced, whole_stats, reduced_stats] = testing::SimulateWholeAndReduced(net, testing::OptionsOf(net));
  EXPECT_NE(std::find(reduced_stats.settled.begin(), reduced_stats.settled.end(), "ground.flange.s (constant)"),
            reduced_stats.settled.end());
  ASSERT_EQ(whole.t.size(), reduced.t.size());
  for (size_t i = 0; i < whole.t.size(); ++i) {
    // v = F/d (1 - exp(-d t / m)): 10 mm/s with a 2 ms time constant.
    const double v = 0.01 * (1.0 - std::exp(-500.0 * whole.t[i]));
    EXPECT_NEAR(reduced[1][i], v, 1e-7) << whole.t[i];
    EXPECT_NEAR(reduced[1][i], whole[1][i], 1e-8) << whole.t[i];
    EXPECT_NEAR(reduced[0][i], whole[0][i], 1e-10) << whole.t[i];
    EXPECT_NEAR(reduced[2][i], whole[2][i], 1e-5) << whole.t[i];  // the ground's reaction
  }
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// A constant pressure source feeding n (restriction + volume) pairs: the reduction settles
// only the source's pressure and flow. With 3 pairs that is 2 of 5 unknowns and the run is
// reduced; with 200 it is 2 of 202, under the 2 % that pay for the copies between reduced
// and full vectors, and the network is integrated whole (the 1e5-node chain of bench_scale
// ran 8 % slower reduced).
TEST(Reduction, ANetworkItHardlyShrinksStaysWhole) {
  for (const int n : {3, 200}) {
    std::string components = R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}})";
    std::string connections = R"(["src.a", "r0.a"])";
    for (int i = 0; i < n; ++i) {
      const std::string k = std::to_string(i);
      components += ", \"r" + k + R"(": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-10}})";
      components += ", \"v" + k + R"(": {"type": "hydraulic.Volume", "params": {"V": "0.1 L", "p0": 0}})";
      connections += ", [\"r" + k + ".b\", \"v" + k + ".a\"" + (i + 1 < n ? ", \"r" + std::to_string(i + 1) + ".a\"]" : "]");
    }
    const auto net = testing::Load("{\"components\": {" + components + "}, \"connections\": [" + connections +
                                   R"(], "simulation": {"t_end": 0.01, "output_interval": "5 ms", "init": "given"}})");
    solvers::SolverStats stats;
    testing::Simulate(net, testing::OptionsOf(net), &stats);
    EXPECT_EQ(stats.eliminated, n == 3 ? 2 : 0) << n << " pairs";
    EXPECT_EQ(stats.unknowns, net.network->size() - stats.eliminated) << n << " pairs";
  }
}

}  // namespace
}  // namespace hydromech
