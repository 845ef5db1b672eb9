// The netlist netlists/reduced_brake_system.json (assembled from components)
// against the hand-written five-ODE reference (thesis 3.167, errata: docs/validation.md) on scenario 1
// (open-loop steps, figs. 4.1b/4.4) at rtol 1e-8: within 0.05 bar in pressure
// and 1 micrometre in piston position at every output time.
#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks/reference/reduced_brake_reference.hpp"
#include "benchmarks/reference/scenario1.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

size_t Column(const netlists::LoadedNetlist& net, const std::string& name) {
  for (size_t k = 0; k < net.outputs.size(); ++k) {
    if (net.outputs[k].name == name) return k;
  }
  ADD_FAILURE() << "no output " << name;
  return 0;
}

TEST(ReducedBrakeSystem, NetlistAgreesWithHandWrittenReferenceOnScenario1) {
  const auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json",
                                             {{"u.points", reference::Scenario1PointsJson()}}, DefaultRegistry());
  solvers::SimulationOptions opt = testing::OptionsOf(net);
  opt.t_end = reference::kScenario1End;
  opt.rtol = opt.atol = 1e-8;
  opt.output_interval = 0.01;
  const auto tr = testing::Simulate(net, opt);
  const auto ref = reference::SimulateReference(reference::ReferenceParameters{}, reference::kScenario1Input,
                                                reference::kScenario1End, 0.01, 1e-8);
  const size_t ip = Column(net, "p_brake"), ix = Column(net, "x_piston"), is = Column(net, "x_spool");
  ASSERT_EQ(tr.t.size(), ref.t.size());
  double worst_p = 0.0, worst_x = 0.0, worst_s = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    ASSERT_NEAR(tr.t[i], ref.t[i], 1e-9);
    worst_p = std::max(worst_p, std::abs(tr[ip][i] - ref.p[i]));
    worst_x = std::max(worst_x, std::abs(tr[ix][i] - ref.x[i]));
    worst_s = std::max(worst_s, std::abs(tr[is][i] - ref.x_spool[i]));
  }
  RecordProperty("max_dp_bar", std::to_string(worst_p * 1e-5));
  RecordProperty("max_dx_um", std::to_string(worst_x * 1e6));
  EXPECT_LT(worst_p, 0.05e5) << "max pressure difference " << worst_p * 1e-5 << " bar";
  EXPECT_LT(worst_x, 1e-6) << "max position difference " << worst_x * 1e6 << " um";
  EXPECT_LT(worst_s, 1e-6) << "max spool difference " << worst_s;
  // The scenario does what it says: released onto the rear stop, then applied again.
  const auto at = [&](double t) { return static_cast<size_t>(std::lround(t / 0.01)); };
  EXPECT_LT(tr[ix][at(11.9)], -2.0e-3);
  EXPECT_GT(tr[ip][at(11.9)], 100e5);
  EXPECT_GT(tr[ix][at(15.9)], -0.05e-3);
}

}  // namespace
}  // namespace hydromech
