// hydromech sweep in process (issue 13, docs/sweeps.md): the spec's checks, the journal's
// lines, a 20-run Latin hypercube of the reduced brake system against single runs, failed
// runs recorded, a fault campaign with "set" and "edit" faults, and the resume from a journal
// that lost runs. The CLI's kill-and-resume, MPI and HDF5 read-back: sweep_cli_test.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/sweep_spec.hpp"
#include "solvers/sweep/journal.hpp"
#include "solvers/sweep/runner.hpp"
#include "solvers/sweep/sweep_files.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

namespace fs = std::filesystem;
using netlists::ParseSweepSpec;
using solvers::sweep::RunRecord;

const std::string kSource = HYDROMECH_SOURCE_DIR;

/// A scratch folder per test.
std::string Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hydromech_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string SpecError(const std::string& text) {
  try {
    ParseSweepSpec(text, kSource + "/examples/spec.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepSpec, BadInputNamesTheJsonPath) {
  const std::string n = R"("netlist": "charge_volume.json")";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{" + n + R"(, "parameters": {"P": {"range": ["1 bar"], "steps": 3}}})", "parameters.P.range: expected 2 values"},
      {"{" + n + R"(, "parameters": {"P": {"range": ["1 bar", "2 m"], "steps": 3}}})", "parameters.P.range[1]"},
      {"{" + n + R"(, "parameters": {"P": {"range": ["1 bar", "2 bar"], "steps": 1.5}}})", "parameters.P.steps"},
      {"{" + n + R"(, "parameters": {"P": 5}})", "parameters.P: expected an object"},
      {"{" + n + R"(, "parameters": {"P": {"uniform": ["1 bar", "2 bar"]}}})", "parameters.P: a grid needs"},
      {"{" + n + R"(, "parameters": {"P": {"values": []}}})", "parameters.P.values: an empty list"},
      {"{" + n + R"(, "parameters": {"P": {"normal": ["1 bar", "0 bar"]}}, "sampling": {"method": "random", "runs": 3}})",
       "standard deviation"},
      {"{" + n + R"(, "sampling": {"method": "sobolev", "runs": 3}})", "sampling.method: unknown method \"sobolev\""},
      {"{" + n + R"(, "sampling": {"method": "random"}})", "sampling: missing \"runs\""},
      {"{" + n + R"(, "sampling": {"method": "random", "runs": "many"}})", "sampling.runs: expected an integer"},
      {"{" + n + R"(, "faults": [{"name": "x"}]})", "faults[0]: a fault needs \"set\" or \"edit\""},
      {"{" + n + R"(, "faults": [{"name": "x", "set": {"P": {}}}]})", "faults[0].set.P"},
      {"{" + n + R"(, "traces": "some"})", "traces: expected \"none\", \"full\""},
      {"{" + n + R"(, "traces": {"every": 0}})", "traces.every"},
      {"{" + n + R"(, "netlists": "x.json"})", "netlists"},
      {R"({"netlist": "a.json", "scenarios": {"b": "b.json"}})", "give \"netlist\""},
      {"{" + n + R"(, "run_wall_limit": "-1 s"})", "run_wall_limit"},
      {"[1, 2]", "expected a sweep spec object"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_NE(SpecError(text).find(expected), std::string::npos) << text << "\n  -> " << SpecError(text);
  }
}

TEST(SweepSpec, OverridesKeepTheUnitAndLabelsTheirWords) {
  const netlists::SweepSpec spec = ParseSweepSpec(
      R"({"netlist": "charge_volume.json", "parameters": {"P": {"range": ["100 bar", "150 bar"], "steps": 3},
          "form": {"values": ["PQ", "QP"]}, "G": {"values": [1e-11, 2e-11]}}})",
      kSource + "/examples/spec.json");
  ASSERT_EQ(spec.parameters.size(), 3u);
  EXPECT_EQ(spec.parameters[0].OverrideText(125e5), "125 bar");
  EXPECT_EQ(spec.parameters[0].Display(125e5), 125.0);
  EXPECT_EQ(spec.parameters[1].OverrideText(1.0), "QP");
  EXPECT_EQ(spec.parameters[2].OverrideText(2e-11), "2e-11");
  EXPECT_EQ(spec.scenarios.at(0).netlist, kSource + "/examples/charge_volume.json");
}

TEST(SweepJournal, LinesRoundTripAndACutOrAlteredLineIsIgnored) {
  RunRecord r;
  r.id = 17;
  r.status = "solver_failure";
  r.message = "at t = 1.5 s:\n\tIDA_CONV_FAIL \\ v15";
  r.metrics = {{"t_touch", "s", "pass", 0.125}, {"p_max", "bar", "undefined", std::nan("")}};
  r.stats = {{"steps", 1234}, {"wall_seconds", 0.1 + 0.2}};
  r.trace = true;
  std::string line = solvers::sweep::FormatLine(r);
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  RunRecord back;
  ASSERT_TRUE(solvers::sweep::ParseLine(line, back));
  EXPECT_EQ(back.id, 17);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.metrics[0].value, 0.125);
  EXPECT_TRUE(std::isnan(back.metrics[1].value));
  EXPECT_EQ(back.stats[1].second, 0.1 + 0.2);  // %.17g: lossless
  EXPECT_TRUE(back.trace);
  for (size_t cut : {size_t{5}, line.size() / 2, line.size() - 1}) {
    EXPECT_FALSE(solvers::sweep::ParseLine(line.substr(0, cut), back)) << cut;
  }
  std::string altered = line;
  altered[8] = altered[8] == '1' ? '2' : '1';
  EXPECT_FALSE(solvers::sweep::ParseLine(altered, back));
}

solvers::sweep::SweepOutcome RunSpec(const std::string& text, const std::string& dir, int jobs,
                                     bool restart = false) {
  const netlists::SweepSpec spec = ParseSweepSpec(text, kSource + "/examples/spec.json");
  solvers::sweep::SweepOptions options;
  options.out = dir + "/sweep.h5";
  options.jobs = jobs;
  options.quiet = true;
  options.restart = restart;
  solvers::sweep::Distribution local;
  return solvers::sweep::RunSweep(spec, options, DefaultRegistry(), local);
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

const char* kReducedLhs = R"({
  "netlist": "../netlists/reduced_brake_system.json",
  "simulation": {"t_end": "2 s"},
  "parameters": {"PS": {"uniform": ["130 bar", "160 bar"]}, "R": {"uniform": ["0 %", "3 %"]},
                 "F0": {"normal": ["75.6 kN", "3 kN"]}},
  "sampling": {"method": "latin-hypercube", "runs": 20, "seed": 7},
  "metrics": {"p_max": {"kind": "max", "of": "p_brake", "unit": "bar"},
              "x_end": {"kind": "final", "of": "x_piston", "unit": "mm", "max": "-0.5 mm"}}
})";

// 20 runs on two threads; each run's figures equal a single run with the same --set values.
TEST(Sweep, TwentyRunsInProcessEqualSingleRunsWithTheSameSettings) {
  const std::string dir = Scratch("lhs");
  const solvers::sweep::SweepOutcome o = RunSpec(kReducedLhs, dir, 2);
  EXPECT_EQ(o.runs, 20);
  EXPECT_EQ(o.ran, 20);
  EXPECT_EQ(o.failed, 0);
  const std::vector<std::string> csv = Lines(dir + "/sweep.csv");
  ASSERT_EQ(csv.size(), 21u);
  EXPECT_EQ(csv[0].rfind("run,scenario,fault,status,verdict,PS [bar],R [%],F0 [kN],p_max [bar],x_end [mm]", 0), 0u)
      << csv[0];
  const netlists::SweepSpec spec = ParseSweepSpec(kReducedLhs, kSource + "/examples/spec.json");
  std::vector<solvers::sweep::Axis> axes;
  for (const netlists::SweepParameter& p : spec.parameters) axes.push_back(p.axis);
  const std::vector<std::vector<double>> samples = solvers::sweep::Sample(axes, spec.design);
  const std::vector<netlists::SweepRun> plan = netlists::PlanRuns(spec, 20);
  for (const int run : {0, 13, 19}) {
    const std::vector<std::string> c = Cells(csv[static_cast<size_t>(run) + 1]);
    ASSERT_EQ(c[3], "ok");
    const std::vector<netlists::Override> set = netlists::RunOverrides(spec, plan[run], samples[run]);
    ASSERT_EQ(set.size(), 3u);
    EXPECT_EQ(set[0].name, "PS");
    EXPECT_EQ(std::stod(set[0].value), std::stod(c[5]));  // the table's numbers read back exactly
    const netlists::LoadedNetlist net =
        netlists::LoadNetlistFile(kSource + "/netlists/reduced_brake_system.json", set, DefaultRegistry());
    solvers::SimulationOptions opt = net.simulation;
    opt.t_end = 2.0;
    const testing::Trajectory tr = testing::Simulate(net, opt);
    size_t p = 0;
    while (net.outputs[p].name != "p_brake") ++p;
    double p_max = -1e300;
    for (const double v : tr[p]) p_max = std::max(p_max, v);
    EXPECT_EQ(std::stod(c[8]), p_max / 1e5) << "run " << run;
  }
  // The parameters fill their Latin-hypercube strata: one PS per 1.5 bar stratum.
  std::vector<int> strata(20, 0);
  for (size_t i = 1; i < csv.size(); ++i) ++strata[static_cast<size_t>((std::stod(Cells(csv[i])[5]) - 130.0) / 1.5)];
  for (const int s : strata) EXPECT_EQ(s, 1);
}

// A "resonance" metric in a sweep linearises each run's own network: the servo valve's mode
// of the reduced brake system is its second-order law, omega0 = 160 rad/s and zeta = 0.6
// (thesis table 4.6), at the steady state and at a state the run kept (0.2 s).
TEST(Sweep, ResonanceMetricsLineariseEachRunsNetwork) {
  const std::string dir = Scratch("resonance");
  const solvers::sweep::SweepOutcome o = RunSpec(R"({
    "netlist": "../netlists/reduced_brake_system.json", "simulation": {"t_end": "0.5 s"},
    "parameters": {"PS": {"values": ["140 bar", "150 bar"]}},
    "metrics": {"f_valve": {"kind": "resonance", "at": "steady", "max_zeta": 0.7, "f_min": "5 Hz", "unit": "Hz"},
                "z_valve": {"kind": "resonance", "at": "0.2 s", "max_zeta": 0.7, "f_min": "5 Hz", "unit": "1",
                            "value": "zeta"}}})", dir, 2);
  EXPECT_EQ(o.failed, 0);
  const std::vector<std::string> csv = Lines(dir + "/sweep.csv");
  ASSERT_EQ(csv.size(), 3u);
  for (size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> c = Cells(csv[i]);
    EXPECT_NEAR(std::stod(c[6]), 160.0 / (2.0 * M_PI), 1e-6) << csv[i];
    EXPECT_NEAR(std::stod(c[7]), 0.6, 1e-9) << csv[i];
  }
}

// A run that cannot load (a negative volume) and one that cannot be solved are recorded with
// their status and message; the others run.
TEST(Sweep, AFailedRunIsRecordedAndTheSweepGoesOn) {
  const std::string dir = Scratch("failed");
  const solvers::sweep::SweepOutcome o = RunSpec(R"({
    "netlist": "charge_volume.json",
    "parameters": {"V": {"values": ["1 L", "-1 L", "2 L"]}},
    "metrics": {"p_end": {"kind": "final", "of": "p", "unit": "bar"}}})", dir, 2);
  EXPECT_EQ(o.runs, 3);
  EXPECT_EQ(o.failed, 1);
  const std::vector<std::string> csv = Lines(dir + "/sweep.csv");
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(Cells(csv[2])[3], "input_error") << csv[2];
  EXPECT_EQ(Cells(csv[2])[4], "error");
  EXPECT_NE(csv[2].find("components.vol"), std::string::npos) << csv[2];
  EXPECT_EQ(Cells(csv[1])[3], "ok");
  EXPECT_EQ(Cells(csv[3])[3], "ok");
}

// Each fault once on each scenario, the nominal run first: a "set" fault (a weaker source)
// and an "edit" fault (a leak to tank through a second restriction, as large as the supply's:
// the volume settles at half the supply pressure).
TEST(Sweep, FaultCampaignAppliesEachFaultToTheNominalPlant) {
  const std::string dir = Scratch("faults");
  const solvers::sweep::SweepOutcome o = RunSpec(R"({
    "netlist": "charge_volume.json",
    "simulation": {"t_end": "1 s"},
    "metrics": {"p_end": {"kind": "final", "of": "p", "unit": "bar", "min": "90 bar"}},
    "faults": [
      {"name": "supply weak", "set": {"P": "80 bar"}},
      {"name": "seal leak", "edit": {
        "components": {"leak": {"type": "hydraulic.LaminarRestriction", "params": {"G": "G"}},
                       "tank": {"type": "hydraulic.PressureSource", "params": {"p": "0 bar"}}},
        "connections": [["leak.a", "vol.a"], ["leak.b", "tank.a"]]}}]})", dir, 1);
  EXPECT_EQ(o.runs, 3);
  EXPECT_EQ(o.limits_failed, 2);
  const std::vector<std::string> csv = Lines(dir + "/sweep.csv");
  ASSERT_EQ(csv.size(), 4u);
  const std::vector<std::string> nominal = Cells(csv[1]), weak = Cells(csv[2]), leak = Cells(csv[3]);
  EXPECT_EQ(nominal[2], "");
  EXPECT_EQ(weak[2], "supply weak");
  EXPECT_EQ(leak[2], "seal leak");
  EXPECT_EQ(nominal[4], "pass");
  EXPECT_EQ(weak[4], "fail");
  EXPECT_EQ(leak[4], "fail");
  EXPECT_NEAR(std::stod(nominal[5]), 100.0, 0.01);
  EXPECT_NEAR(std::stod(weak[5]), 80.0, 0.01);
  EXPECT_NEAR(std::stod(leak[5]), 50.0, 0.01);
  EXPECT_EQ(nominal[nominal.size() - 2], "");  // beyond_limits
  EXPECT_EQ(weak[weak.size() - 2], "p_end");
}

// A journal that lost runs (lines cut as by a kill): the same sweep again runs only those and
// ends with the same table; a changed spec is refused unless --restart.
TEST(Sweep, ResumeRunsOnlyWhatTheJournalLacks) {
  const std::string dir = Scratch("resume");
  const std::string spec = R"({
    "netlist": "charge_volume.json",
    "parameters": {"G": {"range": [1e-11, 3e-11], "steps": 6}},
    "metrics": {"p_mid": {"kind": "at", "of": "p", "at": "0.1 s", "unit": "bar"}}, "traces": "full"})";
  RunSpec(spec, dir, 2);
  const std::vector<std::string> first = Lines(dir + "/sweep.csv");
  fs::path part;
  for (const auto& e : fs::directory_iterator(dir + "/sweep.h5.journal")) {
    if (e.path().extension() == ".tsv") part = e.path();
  }
  std::vector<std::string> lines = Lines(part.string());
  ASSERT_EQ(lines.size(), 6u);
  {
    std::ofstream out(part, std::ios::trunc);
    for (size_t i = 0; i < 3; ++i) out << lines[i] << "\n";
    out << lines[3].substr(0, lines[3].size() / 2);  // cut in the middle by the kill
  }
  const solvers::sweep::SweepOutcome again = RunSpec(spec, dir, 1);
  EXPECT_EQ(again.skipped, 3);
  EXPECT_EQ(again.ran, 3);
  const std::vector<std::string> second = Lines(dir + "/sweep.csv");
  ASSERT_EQ(second.size(), first.size());
  const std::vector<std::string> header = Cells(first[0]);
  const auto wall = std::find(header.begin(), header.end(), "wall_seconds") - header.begin();
  ASSERT_LT(static_cast<size_t>(wall), header.size());
  for (size_t i = 0; i < first.size(); ++i) {
    std::vector<std::string> a = Cells(first[i]), b = Cells(second[i]);
    a.erase(a.begin() + wall);  // the only column that differs
    b.erase(b.begin() + wall);
    EXPECT_EQ(a, b) << i;
  }
  std::string changed = spec;
  changed.replace(changed.find("\"steps\": 6"), 10, "\"steps\": 7");
  EXPECT_THROW(RunSpec(changed, dir, 1), core::InputError);
  EXPECT_EQ(RunSpec(changed, dir, 1, true).ran, 7);
}

}  // namespace
}  // namespace hydromech
