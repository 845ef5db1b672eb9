// The brake channel's fault campaign (issue 13, item 5; examples/sweeps/brake_channel_faults.json,
// docs/sweeps.md "Fault campaigns"): the spec as shipped, run in process, gives each single
// fault the verdict that physics gives it (the disc springs apply the brake whenever the
// pressure goes; a fault that keeps the pressure up or weakens the springs fails), and moves
// its key figure the right way from the nominal stop. A fault edit that no longer loads, a
// limit that moved or a component whose behaviour changed fails here. One test: the campaign
// (12 runs, about 5 s on one core) runs once.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include "netlists/sweep_spec.hpp"
#include "solvers/sweep/runner.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HYDROMECH_SOURCE_DIR;
const std::string kSpec = kSource + "/examples/sweeps/brake_channel_faults.json";

/// One row of the summary CSV by column name without the unit ("F_end [kN]" -> "F_end").
struct Row {
  std::map<std::string, std::string> cell;
  const std::string& operator[](const std::string& name) const {
    static const std::string missing = "(no such column)";
    const auto it = cell.find(name);
    return it == cell.end() ? missing : it->second;
  }
  /// A metric's value; NaN when it is empty (a level never crossed).
  double operator()(const std::string& name) const {
    const std::string& v = (*this)[name];
    return v.empty() || v == "(no such column)" ? std::nan("") : std::stod(v);
  }
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

/// The rows by fault name ("nominal" for the run without one). The message (the last column,
/// quoted when it holds commas) is not read.
std::map<std::string, Row> ReadTable(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names = Split(line);
  for (std::string& n : names) n = n.substr(0, n.find(" ["));
  std::map<std::string, Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Split(line);
    Row r;
    for (size_t i = 0; i + 1 < names.size() && i < cells.size(); ++i) r.cell[names[i]] = cells[i];
    rows[r["fault"].empty() ? "nominal" : r["fault"]] = r;
  }
  return rows;
}

/// The campaign, run once: ctest runs each TEST in a process of its own, so the checks are
/// groups of one test rather than tests sharing a fixture.
struct Campaign {
  solvers::sweep::SweepOutcome outcome;
  std::map<std::string, Row> rows;
  size_t faults = 0;
  nlohmann::json metrics;  // the spec's "metrics"
  const Row& operator[](const std::string& fault) const {
    const auto it = rows.find(fault);
    if (it == rows.end()) {
      static const Row none;
      ADD_FAILURE() << "no run of " << fault;
      return none;
    }
    return it->second;
  }
};

Campaign RunCampaign() {
  const fs::path dir = fs::temp_directory_path() / ("hydromech_faults_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const netlists::SweepSpec spec = netlists::LoadSweepSpec(kSpec);
  solvers::sweep::SweepOptions options;
  options.out = (dir / "faults.h5").string();
  options.jobs = 1;
  options.quiet = true;
  solvers::sweep::Distribution local;
  Campaign c;
  c.outcome = solvers::sweep::RunSweep(spec, options, DefaultRegistry(), local);
  c.rows = ReadTable(solvers::sweep::SummaryCsvPath(options.out));
  c.faults = spec.faults.size();
  c.metrics = nlohmann::json::parse(spec.metrics);
  fs::remove_all(dir);
  return c;
}

constexpr double kFReq = 4 * 75.6;  // F_req = N F0 [kN]
constexpr double kFull = 8 * 75.6;  // 2N F0 [kN], the stand fully applied

TEST(BrakeChannelFaults, EachSingleFaultHasTheVerdictOfItsPhysicsAndMovesItsFigure) {
  const Campaign c = RunCampaign();

  // Every fault ran (none is a solver failure) and exactly the four that do not apply the brake
  // as required fail a limit; the verdicts are the physics of each fault.
  {
    SCOPED_TRACE("the verdicts");
    EXPECT_EQ(c.faults, 11u);
    EXPECT_EQ(c.outcome.runs, 12);
    EXPECT_EQ(c.outcome.failed, 0);
    EXPECT_EQ(c.outcome.limits_failed, 4);
    const std::map<std::string, std::string> verdict = {
        {"nominal", "pass"},          {"v14_stuck_open", "pass"},   {"v16_stuck_closed", "fail"},
        {"v16_stuck_open", "pass"},   {"v17_stuck_closed", "fail"}, {"v15_stuck_closed", "pass"},
        {"springs_weak_20", "fail"},  {"spring_broken_one", "fail"}, {"seal_leak", "pass"},
        {"pipe_burst", "pass"},       {"accumulator_lost", "pass"}, {"controller_frozen", "pass"}};
    // The limits of the spec's header (a verdict alone would not see one moved: v17 stuck
    // closed fails two of them).
    const std::vector<std::array<std::string, 3>> limits = {{"t_touch", "max", "300 ms"},
                                                             {"t_90", "max", "500 ms"},
                                                             {"F_end", "min", "N*F0"},
                                                             {"p_hold", "max", "p9 + range9"}};
    for (const auto& [metric, side, limit] : limits) EXPECT_EQ(c.metrics[metric].value(side, ""), limit) << metric;
    ASSERT_EQ(c.rows.size(), verdict.size());
    for (const auto& [fault, expected] : verdict) {
      EXPECT_EQ(c[fault]["status"], "ok") << fault;
      EXPECT_EQ(c[fault]["verdict"], expected) << fault;
    }
  }

  // The nominal stop of docs/brake-channel.md: linings on the disc after 35 ms, the final force
  // of relief valve 9's 50 bar, 4.6 % above F_req; the accumulator discharged.
  {
    SCOPED_TRACE("the nominal stop");
    const Row& n = c["nominal"];
    EXPECT_NEAR(n("t_touch"), 35.0, 3.0);
    EXPECT_NEAR(n("t_90"), 217.0, 10.0);
    EXPECT_NEAR(n("F_end"), 316.2, 0.5);
    EXPECT_GT(n("F_end"), kFReq);
    EXPECT_NEAR(n("p_hold"), 50.0, 0.5);
    EXPECT_NEAR(n("p_min"), 50.0, 0.5);
    EXPECT_NEAR(n("p_supply_min"), 139.8, 1.0);
    EXPECT_LT(n("p_supply_end"), 1.0);
  }

  // Faults that keep the pressure from being held by relief valve 9 drain the brake: more force.
  {
    SCOPED_TRACE("faults that drain the brake");
    const Row& n = c["nominal"];
    for (const std::string fault : {"v14_stuck_open", "seal_leak", "pipe_burst"}) {
      const Row& r = c[fault];
      EXPECT_GT(r("F_end"), 0.95 * kFull) << fault;  // nearly the full spring force: p -> 0
      EXPECT_LT(r("p_min"), 5.0) << fault;
      EXPECT_LE(r("t_touch"), n("t_touch") + 1.0) << fault;
    }
    // The burst pipe never let the brake release: applied before the stop, fully.
    EXPECT_EQ(c["pipe_burst"]("t_touch"), 0.0);
    EXPECT_LT(c["pipe_burst"]("p_supply_min"), 50.0);  // the servo valve feeds the burst
  }

  // Valve 16 stuck closed: after the prime application nothing takes the pressure below valve
  // 10's 100 bar, just under the 107 bar where the linings touch: they touch, with almost no force.
  {
    SCOPED_TRACE("valve 16 stuck closed");
    const Row& r = c["v16_stuck_closed"];
    EXPECT_NEAR(r("p_hold"), 100.0, 1.0);
    EXPECT_LT(r("F_end"), 0.15 * c["nominal"]("F_end"));
    EXPECT_TRUE(std::isnan(r("t_90")));  // 90 % of F_req never reached
    EXPECT_LT(r("t_touch"), 300.0);      // touching alone is not braking
  }

  // Valve 17 stuck closed (scenario 3 of docs/brake-channel.md): no prime application, relief
  // valve 9 alone closes the air gap: the same final force, the application too slow.
  {
    SCOPED_TRACE("valve 17 stuck closed");
    const Row& n = c["nominal"];
    const Row& r = c["v17_stuck_closed"];
    EXPECT_GT(r("t_touch"), 300.0);
    EXPECT_GT(r("t_touch"), n("t_touch") + 200.0);
    EXPECT_GT(r("t_90"), 500.0);
    EXPECT_GT(r("t_90"), n("t_90") + 200.0);
    EXPECT_NEAR(r("F_end"), n("F_end"), 1.0);
  }

  // Weak springs: 20 % less spring force costs 38 % of the force at 50 bar (the pressure's
  // counterforce stays), and the touch pressure (85 instead of 107 bar) falls below valve 10's
  // setting, so that the prime application no longer closes the gap. One broken stack of eight:
  // 7/8 of the force, below F_req (the channel has 4.6 % to spare at relief valve 9's setting).
  {
    SCOPED_TRACE("weak and broken springs");
    const Row& n = c["nominal"];
    const Row& weak = c["springs_weak_20"];
    EXPECT_LT(weak("F_end"), 0.7 * n("F_end"));
    EXPECT_GT(weak("F_end"), 0.5 * n("F_end"));
    EXPECT_GT(weak("t_touch"), 300.0);
    const Row& broken = c["spring_broken_one"];
    EXPECT_NEAR(broken("F_end"), 7.0 / 8.0 * n("F_end"), 1.0);
    EXPECT_LT(broken("F_end"), kFReq);
    EXPECT_LT(broken("t_touch"), 300.0);
  }

  // Faults away from the brake's path: the safety circuit's valve 14 cuts the servo valve off, so
  // that neither the controller nor the supply matters to the stop.
  {
    SCOPED_TRACE("faults off the brake's path");
    const Row& n = c["nominal"];
    for (const std::string fault : {"v15_stuck_closed", "accumulator_lost", "controller_frozen", "v16_stuck_open"}) {
      const Row& r = c[fault];
      EXPECT_NEAR(r("F_end"), n("F_end"), 1.0) << fault;
      EXPECT_NEAR(r("p_hold"), n("p_hold"), 0.5) << fault;
    }
    for (const std::string fault : {"v15_stuck_closed", "accumulator_lost", "controller_frozen"}) {
      EXPECT_NEAR(c[fault]("t_touch"), n("t_touch"), 3.0) << fault;
    }
    EXPECT_GT(c["v15_stuck_closed"]("p_supply_end"), 100.0);  // the accumulator keeps its charge
    EXPECT_LT(c["accumulator_lost"]("p_supply_min"), 60.0);   // the release empties the supply
    EXPECT_EQ(c["v16_stuck_open"]("t_touch"), 0.0);           // it could never release
    EXPECT_LT(c["v16_stuck_open"]("p_supply_min"), n("p_supply_min") - 5.0);  // servo flow into valve 9
  }
}

}  // namespace
}  // namespace hydromech
