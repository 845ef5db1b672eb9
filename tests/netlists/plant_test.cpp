// The whole plant (netlists/plant/, docs/plant.md): four brake channels, the power unit,
// the friction hoist and the CCUs, simulated and reported through the netlist's metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "solvers/metrics.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

std::string Plant(const std::string& file) { return std::string(HYDROMECH_SOURCE_DIR) + "/netlists/plant/" + file; }

struct PlantRun {
  testing::Trajectory tr;
  std::map<std::string, double> metrics;  // SI
  std::vector<std::string> names;         // output columns
  const std::vector<double>& Column(const std::string& name) const {
    for (size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) return tr[k];
    }
    throw std::runtime_error("no column " + name);
  }
};

PlantRun Simulate(const netlists::LoadedNetlist& net) {
  PlantRun r;
  r.tr = testing::Simulate(net, testing::OptionsOf(net));
  solvers::Series s;
  s.t = r.tr.t;
  for (const auto& o : net.outputs) r.names.push_back(o.name);
  s.names = r.names;
  s.columns = r.tr.columns;
  for (const solvers::MetricResult& m : solvers::EvaluateMetrics(net.metrics, s, net.parameters)) {
    r.metrics[m.name] = m.value;
    std::printf("  %-12s %12.5g %s\n", m.name.c_str(), m.display, m.unit.c_str());
  }
  return r;
}

PlantRun SimulateFile(const std::string& file, const std::vector<netlists::Override>& overrides = {}) {
  return Simulate(netlists::LoadNetlistFile(Plant(file), overrides, DefaultRegistry()));
}

// The lowering stop (docs/plant.md): 12 m/s, deceleration-controlled at 1.5 m/s^2. The
// regulated deceleration within 0.1 m/s^2 of the set point, the linings on the disc within
// 0.3 s, a stopping distance of v^2/(2a) = 48 m plus the 0.5-1 s before the brakes take
// hold, traction kept (slip margin > 0), full application at standstill holding the rated
// payload's unbalance with the thesis's factor.
TEST(Plant, LoweringStopRegulatesTheDecelerationAndKeepsTraction) {
  const PlantRun r = SimulateFile("mine_hoist.json");
  EXPECT_NEAR(r.metrics.at("a_reg"), 1.5, 0.1);
  EXPECT_LT(r.metrics.at("t_touch"), 0.3);
  EXPECT_GT(r.metrics.at("s_stop"), 48.0);
  EXPECT_LT(r.metrics.at("s_stop"), 60.0);
  EXPECT_GT(r.metrics.at("margin_min"), 0.0);
  // At standstill all four channels apply fully: 16 calipers x 2 x mu x FC(p = 0) x (DB - wl)/2.
  EXPECT_NEAR(r.metrics.at("T_hold"), 2.03e6, 0.02e6);
  EXPECT_GT(r.metrics.at("holding"), 1.5);
  EXPECT_NEAR(r.Column("v").back(), 0.0, 1e-3);
}

// The four identical channels against one channel instance counted four times (its flows
// into the power unit and its torque on the pulley multiplied by 4): the same stop.
TEST(Plant, FourIdenticalChannelsEqualOneChannelCountedFourTimes) {
  const std::string once = R"({
    "extends": ")" + Plant("mine_hoist.json") + R"(",
    "components": {"ch2": null, "ch3": null, "ch4": null, "ccu2": null, "ccu3": null, "ccu4": null,
                   "disc2": null, "disc3": null, "disc4": null,
                   "ch1": {"count": 4}, "disc1": {"count": "4*N_cal"}, "F_sum": null, "TB_sum": null,
                   "lever1": null, "lever2": null, "lever3": null, "lever4": null},
    "simulation": {"t_end": "3 s"},
    "metrics": {"t_stop": null, "F_reg": null, "t_90": null, "s_stop": null, "a_stop": null, "a_reg": null,
                "a_peak": null, "jerk_peak": null, "margin_min": null, "T_hold": null, "holding": null,
                "t_touch": null, "p_peak": null, "supply_dip": null},
    "outputs": [{"name": "v", "var": "hoist.w", "scale": "dir*r"}, {"name": "p_brake1", "var": "ch1.p"},
                {"name": "p_supply", "var": "pu.P"}]
  })";
  std::string four = once;
  const size_t c = four.find(R"("components")"), sim = four.find(R"("simulation")");
  four.replace(c, sim - c, R"("components": {"F_sum": null, "TB_sum": null, "lever1": null, "lever2": null, "lever3": null,
                                             "lever4": null},
    )");
  const PlantRun a = Simulate(testing::Load(four));
  const PlantRun b = Simulate(testing::Load(once));
  ASSERT_EQ(a.tr.t.size(), b.tr.t.size());
  double dv = 0.0, dp = 0.0, ds = 0.0;
  for (size_t i = 0; i < a.tr.t.size(); ++i) {
    dv = std::max(dv, std::abs(a.tr[0][i] - b.tr[0][i]));
    dp = std::max(dp, std::abs(a.tr[1][i] - b.tr[1][i]));
    ds = std::max(ds, std::abs(a.tr[2][i] - b.tr[2][i]));
  }
  std::printf("four channels vs one x 4: max |dv| = %.2e m/s, |dp_brake| = %.2e bar, |dp_supply| = %.2e bar\n", dv,
              dp / 1e5, ds / 1e5);
  EXPECT_LT(dv, 2e-3);
  EXPECT_LT(dp, 0.5e5);  // during the prime dump (1000 bar/s) the two step sequences differ by ~0.3 ms
  EXPECT_LT(ds, 0.1e5);
  EXPECT_LT(a.tr[0].back(), 11.0);  // it did brake
}

// Static holding with twice the payload: all four channels hold it; with channel 1's brakes
// lost (no torque from them) the holding torque is three quarters (thesis 1.2.1: a channel
// failure costs at most a quarter of the capacity) and still holds twice the payload.
TEST(Plant, OneChannelLostCostsAQuarterOfTheHoldingCapacity) {
  const PlantRun all = SimulateFile("mine_hoist_holding.json", {{"k_payload", "2"}});
  const PlantRun lost = SimulateFile("mine_hoist_holding.json", {{"k_payload", "2"}, {"mu1", "0"}});
  EXPECT_NEAR(lost.metrics.at("T_hold") / all.metrics.at("T_hold"), 0.75, 0.005);
  EXPECT_NEAR(all.metrics.at("holding"), 1.72, 0.02);
  EXPECT_GT(lost.metrics.at("holding"), 1.0);
  EXPECT_LT(std::abs(all.metrics.at("slip")), 1e-3);
  EXPECT_LT(std::abs(lost.metrics.at("slip")), 1e-3);
}

// The hoisting stop with each channel's flow control valve 8 ahead of valve 15 (the other
// order of fig. 2.2's discharge path): when valve 15 closes behind valve 8 the flow into the
// passage between them dies away. With the valve's flows balanced (before 2026-12-18) IDA's
// Newton iteration diverged there (IDA_CONV_FAIL at h = 1e-12 s); the balance of the metering
// drops (docs/hydraulic-laws.md) stops like the plant's own order.
TEST(Plant, FlowControlValveAheadOfValve15Stops) {
  std::string channel = netlists::ReadFile(Plant("channel.json"), "test");
  const std::pair<std::string, std::string> swaps[] = {
      {R"(["cv18.b", "acc6.a", "servo.P", "v15.a"])", R"(["cv18.b", "acc6.a", "servo.P", "fcv8.a"])"},
      {R"(["v15.b", "fcv8.a", "n15.a"])", R"(["fcv8.b", "v15.a", "n15.a"])"},
      {R"(["servo.T", "v16.b", "rv10.b", "fcv8.b"])", R"(["servo.T", "v16.b", "rv10.b", "v15.b"])"}};
  for (const auto& [from, to] : swaps) {
    const size_t at = channel.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    channel.replace(at, from.size(), to);
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hydromech_channel_fcv8_first.json";
  std::ofstream(file) << channel;
  std::string plant = netlists::ReadFile(Plant("mine_hoist.json"), "test");
  const std::string entry = R"("plant.Channel": "channel.json")";
  const size_t at = plant.find(entry);
  ASSERT_NE(at, std::string::npos);
  plant.replace(at, entry.size(), R"("plant.Channel": ")" + file.string() + "\"");
  const PlantRun r = Simulate(netlists::LoadNetlistText(plant, "mine_hoist (valve 8 ahead of 15)", {{"dir", "-1"}},
                                                        DefaultRegistry(), Plant("")));
  std::filesystem::remove(file);
  EXPECT_NEAR(r.metrics.at("a_reg"), 1.5, 0.1);
  EXPECT_GT(r.metrics.at("margin_min"), 0.0);
  EXPECT_GT(r.metrics.at("s_stop"), 40.0);
  EXPECT_LT(r.metrics.at("s_stop"), 60.0);
}

}  // namespace
}  // namespace hydromech
