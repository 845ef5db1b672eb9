// The single brake channel of fig. 2.2 (netlists/brake_channel.json) and its emergency
// stop (examples/brake_channel_estop.json), end to end through the solver: what the
// valves of the thesis's section 2.2 are there for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "netlists/json_access.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

struct ChannelRun {
  testing::Trajectory tr;
  std::vector<std::string> names;
  const std::vector<double>& operator[](const std::string& n) const {
    const auto it = std::find(names.begin(), names.end(), n);
    if (it == names.end()) throw std::runtime_error("no output " + n);
    return tr[static_cast<size_t>(it - names.begin())];
  }
  double At(const std::string& n, double t) const {
    const auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t - 1e-9);
    return (*this)[n][static_cast<size_t>(it - tr.t.begin())];
  }
  /// First time >= t0 where column n reaches level from below, interpolated linearly
  /// between output times (as scripts/csv_metrics.sh when ... above, which the example
  /// scripts and the docs' figures use).
  double When(const std::string& n, double level, double t0) const {
    const std::vector<double>& v = (*this)[n];
    for (size_t i = 1; i < tr.t.size(); ++i) {
      if (tr.t[i] < t0 || v[i] < level) continue;
      if (v[i - 1] >= level || tr.t[i - 1] < t0) return tr.t[i];
      return tr.t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (tr.t[i] - tr.t[i - 1]);
    }
    return NAN;
  }
};

ChannelRun Simulate(const std::string& file, const std::vector<netlists::Override>& overrides = {}) {
  const auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/" + file, overrides,
                                             DefaultRegistry());
  ChannelRun r;
  r.tr = testing::Simulate(net, testing::OptionsOf(net));
  for (const auto& o : net.outputs) r.names.push_back(o.name);  // columns carry the outputs' scales
  return r;
}

// Normal operation: the PI controller follows the set point through the servo valve, and
// the supply is the pump and accumulator 6: it dips while the servo valve releases the
// brake and recovers; the pump's compensator and the check valve keep it below p_pump.
TEST(BrakeChannel, NormalOperationSupplyDipsAndRecovers) {
  const ChannelRun r = Simulate("netlists/brake_channel.json");
  const double rest = r.At("p_supply", 0.9);
  EXPECT_GT(rest, 140e5);
  EXPECT_LT(rest, 145e5);
  double low = rest;
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    if (r.tr.t[i] > 1.0 && r.tr.t[i] < 4.0) low = std::min(low, r["p_supply"][i]);
  }
  EXPECT_LT(low, rest - 2e5);  // a visible dip
  EXPECT_GT(low, 90e5);        // but the accumulator never empties (pre-charge 90 bar)
  EXPECT_NEAR(r.At("p_supply", 5.9), rest, 0.2e5);
  // Set points reached: released (on the rear stop), partly applied, released again.
  EXPECT_NEAR(r.At("p_brake", 5.9), 125e5, 1.5e5);
  EXPECT_NEAR(r.At("x_piston", 5.9), -2e-3, 1e-5);
  EXPECT_NEAR(r.At("p_brake", 8.9), 60e5, 1.5e5);
  EXPECT_GT(r.At("F_clamp", 8.9), 100e3);
}

// Emergency stop at t0 = 5 s: 14 blocks the servo valve, 17 opens the prime-application
// valve 10 for 200 ms, relief valve 9 then holds the brake pressure (constant brake
// force), 15/8 discharge the accumulator at the flow control valve's set flow.
TEST(BrakeChannel, EmergencyStopAppliesFastAndHoldsTheReliefPressure) {
  const ChannelRun with = Simulate("examples/brake_channel_estop.json");
  const ChannelRun without = Simulate("examples/brake_channel_estop.json", {{"prime", "0"}});
  const double t0 = 5.0;
  for (const ChannelRun* r : {&with, &without}) {
    EXPECT_NEAR(r->At("p_brake", t0 - 0.01), 125e5, 1.5e5);     // released before
    EXPECT_NEAR(r->At("x_piston", t0 - 0.01), -2e-3, 1e-5);
    EXPECT_GT(r->At("p_brake", 10.9), 49.5e5);                   // held by relief valve 9 at its setting p9
    EXPECT_LT(r->At("p_brake", 10.9), 50.5e5);
    EXPECT_LT(std::abs(r->At("u", t0 + 0.1)), 1e-9);             // the controller has dropped out
    EXPECT_LT(r->At("s_14", t0 + 0.2), 1e-3);                    // valve 14 closed
    // The clamping force is F0 - A p of each of the 8 halves, plus the spring's small extra
    // compression: 8 (75.6 kN - 74.6 cm^2 * 50 bar) = 306 kN, within 5 %.
    EXPECT_NEAR(r->At("F_clamp", 10.9), 8 * (75.6e3 - 74.6e-4 * r->At("p_brake", 10.9)), 0.05 * 306e3);
    // Valve 8 discharges the accumulator at its set flow (15 l/min) until it is empty.
    EXPECT_NEAR(r->At("q_8", t0 + 1.0), 15.0 / 60000.0, 0.05 * 15.0 / 60000.0);
    EXPECT_LE(r->At("V_acc", 10.9), 0.0);
  }
  const double final_with = with.At("F_clamp", 10.9), final_without = without.At("F_clamp", 10.9);
  EXPECT_NEAR(final_with, final_without, 1e-3 * final_with);  // the same end state
  const double touch_with = with.When("F_clamp", 1.0, t0) - t0, touch_without = without.When("F_clamp", 1.0, t0) - t0;
  const double t90_with = with.When("F_clamp", 0.9 * final_with, t0) - t0;
  const double t90_without = without.When("F_clamp", 0.9 * final_without, t0) - t0;
  // The prime-application valve closes the air gap within its 200 ms window, about 9 times
  // faster than relief valve 9 alone: the figures of README.md and docs/brake-channel.md,
  // to their resolution of 1 ms (the output interval) and 0.1 kN.
  EXPECT_NEAR(touch_with, 0.034, 1e-3);
  EXPECT_NEAR(t90_with, 0.226, 1e-3);
  EXPECT_NEAR(touch_without, 0.305, 1e-3);
  EXPECT_NEAR(t90_without, 0.528, 1e-3);
  EXPECT_NEAR(final_with, 316.2e3, 0.1e3);
  // Valve 8 empties the accumulator 3.97 s after t0 (docs/brake-channel.md).
  const auto empty = std::find_if(with.tr.t.begin(), with.tr.t.end(), [&](double t) {
    return t > t0 && with.At("V_acc", t) <= 0.0;
  });
  ASSERT_NE(empty, with.tr.t.end());
  EXPECT_NEAR(*empty - t0, 3.97, 0.01);
  EXPECT_GT(with.At("q_10", t0 + 0.02), 50.0 / 60000.0);  // valve 10 dumps a large flow
  EXPECT_LT(std::abs(without.At("q_10", t0 + 0.02)), 1e-7);
}

// The same stop with 40 m of 16 mm pipe (LumpedLine, 20 segments) between the valve
// block and the stand: the pipe's resistance and inertia delay the application, the end
// state is the same.
TEST(BrakeChannel, FortyMetresOfPipeDelayTheApplication) {
  const ChannelRun direct = Simulate("examples/brake_channel_estop.json");
  const ChannelRun piped = Simulate("examples/brake_channel_estop_pipe.json");
  const double t0 = 5.0;
  const double touch_direct = direct.When("F_clamp", 1.0, t0) - t0;
  const double touch_piped = piped.When("F_clamp", 1.0, t0) - t0;
  EXPECT_GT(touch_piped, 2.0 * touch_direct);
  // The figures of README.md and docs/brake-channel.md (1 ms, 0.1 kN).
  EXPECT_NEAR(touch_piped, 0.155, 1e-3);
  EXPECT_NEAR(piped.When("F_clamp", 0.9 * piped.At("F_clamp", 10.9), t0) - t0, 0.423, 1e-3);
  EXPECT_NEAR(piped.At("F_clamp", 10.9), 321.8e3, 0.1e3);
  EXPECT_NEAR(piped.At("F_clamp", 10.9), direct.At("F_clamp", 10.9), 0.05 * direct.At("F_clamp", 10.9));
  EXPECT_NEAR(piped.At("x_piston", t0 - 0.01), -2e-3, 1e-5);  // released before the stop
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// The pipe design chart's netlist (examples/design/estop_pipe_design.json): its metrics
// through `hydromech report --check` (the validity limits met), the figures of
// docs/brake-channel.md (1 ms, 0.1 kN, 0.01 Hz). A 10 % weaker stack touches below valve 10's
// setting: 240 ms instead of 43 ms at 5 m x 25 mm.
std::map<std::string, double> ReportedFigures(const testing::TempDir& dir, const std::string& args) {
  const std::string netlist = std::string(HYDROMECH_SOURCE_DIR) + "/examples/design/estop_pipe_design.json";
  const auto r = testing::RunCli("report '" + netlist + "' -o run.csv --check --quiet " + args, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::map<std::string, double> figures;
  if (r.exit_code != 0) return figures;
  const netlists::Json report = netlists::Json::parse(dir.Read("run.report.json"));
  for (const auto& m : report["metrics"]) {
    if (m["value"].is_number()) figures[m["name"].get<std::string>()] = m["value"].get<double>();
  }
  return figures;
}

TEST(BrakeChannel, DesignNetlistReportsTheChartsFigures) {
  testing::TempDir dir;
  std::map<std::string, double> f = ReportedFigures(dir, "");
  EXPECT_NEAR(f["t_touch"], 0.154, 1e-3);
  EXPECT_NEAR(f["t_90"], 0.4231, 1e-3);
  EXPECT_NEAR(f["F_final"], 322.1e3, 0.1e3);
  EXPECT_NEAR(f["f_line"], 13.09, 0.01);
  EXPECT_NEAR(f["zeta_line"], 0.103, 1e-3);
  f = ReportedFigures(dir, "--set L_pipe=5m --set d_pipe=25mm --set k_spring=0.9");
  EXPECT_NEAR(f["t_touch"], 0.240, 1e-3);
}

}  // namespace
}  // namespace hydromech
