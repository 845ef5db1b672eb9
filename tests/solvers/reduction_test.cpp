// The optional reduction (core/reduction.cpp): constants and dangling algebraic
// unknowns removed before integration give the same trajectories and outputs,
// including the through values and reactions that were removed.
#include <gtest/gtest.h>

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
  solvers::SolverStats full_stats, reduced_stats;
  const auto full = testing::Simulate(net, opt, &full_stats);
  opt.reduce = true;
  const auto reduced = testing::Simulate(net, opt, &reduced_stats);
  EXPECT_EQ(full_stats.unknowns, 17);
  EXPECT_EQ(reduced_stats.unknowns, 8);
  EXPECT_EQ(reduced_stats.eliminated, 9);
  ASSERT_EQ(full.t.size(), reduced.t.size());
  const size_t cols = net.outputs.size();
  for (size_t i = 0; i < full.t.size(); ++i) {
    for (size_t k = 0; k < cols; ++k) {
      const double scale = 1e-3 * std::abs(full[k][i]) + (net.outputs[k].name == "p_brake" ? 2e3 : 1e-9);
      EXPECT_NEAR(reduced[k][i], full[k][i], scale) << net.outputs[k].name << " at t = " << full.t[i];
    }
  }
  // The removed supply flow is the valve's P flow, and the housing carries the spring force.
  EXPECT_GT(std::abs(reduced[cols - 2].back()), 0.0);
  EXPECT_GT(reduced[cols - 1][0], 70e3);  // per half: the reaction is not multiplied
}

}  // namespace
}  // namespace hydromech
