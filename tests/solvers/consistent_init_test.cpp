// The consistent initialisation's fallback (solvers/consistent_init.hpp): KINSOL's exact
// Newton where IDACalcIC's modified Newton gives up.
#include "solvers/consistent_init.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/reduction.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

// An accumulator at 150 bar discharged to tank through `path` (its components, joined to
// "acc.a" and "tank.a" by `connections`), started from the given values (`init: given`).
netlists::LoadedNetlist Discharge(const std::string& path, const std::string& connections, const std::string& outputs) {
  return testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "acc": {"type": "hydraulic.Accumulator", "params": {"V0": "4 L", "p_pre": "90 bar", "p0": "150 bar"}},
      "tank": {"type": "hydraulic.Tank"}, )" + path + R"(},
    "connections": )" + connections + R"(,
    "simulation": {"t_end": 12, "rtol": 1e-8, "atol": 1e-8, "output_interval": "0.5 s", "init": "given"},
    "outputs": ["acc.V", "acc.a.p")" + outputs + R"(]
  })");
}

// Through a flow control valve (10 l/min), the metering drop started at 0: on the laminar
// side of the orifice's square root, where each Newton step moves the drop a fraction of the way.
netlists::LoadedNetlist Discharge() {
  return Discharge(R"("fcv": {"type": "hydraulic.FlowControlValve", "params": {"q_set": "10 l/min"}})",
                   R"([["acc.a", "fcv.a"], ["fcv.b", "tank.a"]])", R"(, "fcv.a.q", "fcv.dp_m")");
}

// From the start values, on the reduced DAE (the tank's flow, whose weight dominated
// IDA's norm on the whole network, removed): the drop settles inside the compensator's
// range, the accumulator's volume is held and its y' is the valve's flow.
TEST(ConsistentInit, ExactNewtonSettlesAMeteringDropStartedAtZero) {
  const auto net = Discharge();
  const core::Network& nw = *net.network;
  std::vector<double> y0(nw.size()), yp0(nw.size(), 0.0);
  nw.Start(y0.data(), yp0.data());
  const core::ReducedDae dae(nw, 0.0, y0);
  ASSERT_LT(dae.size(), nw.size());
  const int n = dae.size();
  std::vector<double> y(n), yp(n, 0.0), id(n);
  dae.Reduce(y0.data(), y.data());
  for (int j = 0; j < n; ++j) id[j] = dae.differential()[j];
  const std::vector<double> start = y;
  solvers::SundialsWorkspace ws(dae);
  const solvers::ConsistentInitResult r =
      solvers::SolveConsistentInit(ws, 0.0, y.data(), yp.data(), id.data(), dae.nominal().data(), 0.5);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_GT(r.iterations, 3);
  std::vector<double> f(n);
  ws.Residual(0.0, y.data(), yp.data(), f.data());
  std::vector<double> full(nw.size()), full_p(nw.size());
  dae.Expand(0.0, y.data(), yp.data(), full.data(), full_p.data());
  const auto value = [&](const char* name) { return nw.Evaluate(nw.FindProbe(name), 0.0, full.data(), full_p.data()); };
  for (int j = 0; j < n; ++j) {
    if (id[j] != 0.0) EXPECT_EQ(y[j], start[j]) << "differential unknown " << j << " moved";
  }
  // dp_set 5 bar, dp_range 0.5 bar (the valve's defaults): regulating at 150 bar.
  EXPECT_GE(value("fcv.dp_m"), 5e5);
  EXPECT_LE(value("fcv.dp_m"), 5.5e5);
  EXPECT_NEAR(value("fcv.a.q"), 10.0 / 60000.0, 0.05 * 10.0 / 60000.0);
  EXPECT_NEAR(value("acc.V"), y0[nw.FindProbe("acc.V").index], 1e-15);
}

// Through two orifices in series, the node between them started at 0: the balance of two
// square roots at that node, where IDACalcIC's modified Newton gives up. (The flow control
// valve compares drops instead, which IDACalcIC solves.)
netlists::LoadedNetlist OrificePairDischarge() {
  return Discharge(R"("o1": {"type": "hydraulic.Orifice", "params": {"A": "1 mm^2"}},
      "o2": {"type": "hydraulic.Orifice", "params": {"A": "3 mm^2"}})",
                   R"([["acc.a", "o1.a"], ["o1.b", "o2.a"], ["o2.b", "tank.a"]])", "");
}

// The whole run with the reduction (which failed at t = 0 with IDA_CONV_FAIL before the
// fallback) agrees with the whole network's.
TEST(ConsistentInit, ReducedDischargeStartsThroughTheFallbackAndAgrees) {
  const auto net = OrificePairDischarge();
  const auto [full, reduced, full_stats, reduced_stats] = testing::SimulateWholeAndReduced(net, testing::OptionsOf(net));
  EXPECT_GE(reduced_stats.exact_newton_inits, 1);
  EXPECT_LT(reduced_stats.unknowns, full_stats.unknowns);
  ASSERT_EQ(full.t.size(), reduced.t.size());
  for (size_t i = 0; i < full.t.size(); ++i) {
    EXPECT_NEAR(reduced[0][i], full[0][i], 1e-7 * 1.5e-3) << full.t[i];  // acc.V [m^3]
    EXPECT_NEAR(reduced[1][i], full[1][i], 1e-6 * 150e5) << full.t[i];   // acc.a.p [Pa]
  }
}

}  // namespace
}  // namespace hydromech
