// Bad input, through the CLI: each mistake has its own message naming the
// place, exit code 2, and no output file is left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "test_support.hpp"

namespace hydromech {
namespace {

struct BadNetlist {
  const char* name;
  std::string json;
  std::string expected;  // a part of the message
};

void PrintTo(const BadNetlist& c, std::ostream* os) { *os << c.name; }

std::string Circuit(const std::string& components, const std::string& connections) {
  return R"({"components": {)" + components + R"(}, "connections": [)" + connections +
         R"(], "simulation": {"t_end": 0.1, "output_interval": 0.01, "init": "given"}})";
}

const std::string kSrc = R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}})";
const std::string kVol = R"("vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}})";
const std::string kRes = R"("r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}})";

std::vector<BadNetlist> Cases() {
  return {
      {"bad_value", Circuit(kSrc + "," + kVol + R"(, "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": "abc"}})",
                            R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       R"(components.r.params.G: expected a number or quantity, got "abc")"},
      {"wrong_dimension", Circuit(kSrc + "," + kRes + R"(, "vol": {"type": "hydraulic.Volume", "params": {"V": "3 bar"}})",
                                  R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       "components.vol.params.V: expected volume [m^3], got pressure [Pa]"},
      {"unknown_unit", Circuit(kSrc + "," + kRes + R"(, "vol": {"type": "hydraulic.Volume", "params": {"V": "3 furlongs"}})",
                               R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       "components.vol.params.V:"},
      {"unknown_type", Circuit(kSrc + R"(, "x": {"type": "hydraulic.Flux"})", R"(["src.a", "x.a"])"),
       R"(components.x.type: unknown component type "hydraulic.Flux")"},
      {"unknown_parameter", Circuit(kSrc + "," + kRes + R"(, "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "Vol": 2}})",
                                    R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       "components.vol.params.Vol: hydraulic.Volume has no parameter 'Vol'"},
      {"missing_required", Circuit(kSrc + "," + kRes + R"(, "vol": {"type": "hydraulic.Volume"})",
                                   R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       "components.vol.params.V: missing required parameter"},
      {"unknown_port", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.c", "vol.a"])"),
       "connections[1][0]: hydraulic.LaminarRestriction 'r' has no port 'c' (did you mean 'a' or 'b'?) (ports: a b)"},
      {"unknown_instance", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "volume.a"])"),
       "connections[1][1]: no component named 'volume'"},
      {"port_connected_twice", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"], ["vol.a", "r.a"])"),
       "connections[2][0]: port vol.a is already connected at connections[1][1]"},
      {"domain_mismatch",
       Circuit(kSrc + R"(, "m": {"type": "mechanical.Mass", "params": {"m": 1}})", R"(["src.a", "m.flange"])"),
       "connections[0][1]: cannot connect m.flange (translational) to src.a (hydraulic)"},
      {"floating_node",
       Circuit(R"("f": {"type": "mechanical.ForceSource", "params": {"F": 10}})", ""),
       "floating node f.flange: no equation determines f.flange.s"},
      {"structurally_singular",
       Circuit(kSrc + R"(, "src2": {"type": "hydraulic.PressureSource", "params": {"p": "20 bar"}})", R"(["src.a", "src2.a"])"),
       "structurally singular netlist"},
      {"undriven_input", Circuit(R"("src": {"type": "hydraulic.PressureSource"}, "o": {"type": "hydraulic.Orifice"}, )" + kVol,
                                 R"(["src.a", "o.a"], ["o.b", "vol.a"], ["src.p_in", "o.area"])"),
       "has no output driving it"},
      {"malformed_json", R"({"components": {"a": {"type": "hydraulic.Tank",}})", "test.json:1:"},
      {"out_of_range", Circuit(kSrc + "," + kRes + R"(, "vol": {"type": "hydraulic.Volume", "params": {"V": "-1 L"}})",
                               R"(["src.a", "r.a"], ["r.b", "vol.a"])"),
       "components.vol.params.V: must be positive, got -0.001 m^3"},
      {"unknown_top_level_key", R"({"component": {}})", "component: unknown key"},
      {"bad_output", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"])").insert(1, R"("outputs": ["vol.b"], )"),
       "outputs[0]: output 'vol.b': hydraulic.Volume 'vol' has no port or variable 'b'"},
  };
}

class CliErrors : public ::testing::TestWithParam<BadNetlist> {};

TEST_P(CliErrors, ClearMessageExitCode2NoOutput) {
  const BadNetlist& c = GetParam();
  testing::TempDir dir;
  dir.Write("test.json", c.json);
  const testing::CliResult r = testing::RunCli("run test.json -o out.csv", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(c.expected), std::string::npos) << "expected \"" << c.expected << "\" in:\n" << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv"));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "test.json") << "left behind: " << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Netlists, CliErrors, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadNetlist>& info) { return std::string(info.param.name); });

TEST(CliErrors, BadSetOverride) {
  testing::TempDir dir;
  dir.Write("test.json", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"])"));
  auto r = testing::RunCli("run test.json -o out.csv --set PS=150bar", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--set PS: the netlist has no parameter 'PS'"), std::string::npos) << r.out;
  r = testing::RunCli("run test.json -o out.csv --set vol.V=12bar", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("components.vol.params.V: expected volume [m^3], got pressure [Pa]"), std::string::npos) << r.out;
  r = testing::RunCli("run test.json --bogus", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("unknown option --bogus"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv"));
}

// Every simulation flag comes from solvers::SimulationOptionTable(): each is accepted with a
// value in units, overrides the netlist's "simulation" block, and a value outside its bound
// is bad input naming the flag. The usage text lists them all.
TEST(Cli, SimulationFlagsFromTheOptionsTable) {
  testing::TempDir dir;
  dir.Write("test.json", Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"])"));
  auto r = testing::RunCli("run test.json -o a.csv --quiet --t0 10ms --t-end 50ms --rtol 1e-8 --atol 1e-9 "
                           "--output-interval 10ms --max-step 1ms --low-order-after-events 1ms --max-order 2 --init steady --reduce",
                           dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream csv(dir.path() + "/a.csv");
  std::string line, last;
  int rows = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) last = line, ++rows;
  EXPECT_EQ(rows, 5);  // 10, 20, ..., 50 ms
  EXPECT_EQ(last.substr(0, last.find(',')), "0.05");
  r = testing::RunCli("run test.json -o c.csv --t-end 50ms", dir.path());  // the reduction says what it removed
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("settled by the reduction: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" (constant)"), std::string::npos) << r.out;
  r = testing::RunCli("run test.json -o c.csv --t-end 50ms --no-reduce", dir.path());  // the whole network
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("settled by the reduction: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0 settled by the reduction)"), std::string::npos) << r.out;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--rtol 0", "--rtol: must be positive"},
      {"--atol -1e-6", "--atol: must be positive"},
      {"--output-interval 0s", "--output-interval: must be positive"},
      {"--max-step -1ms", "--max-step: must be >= 0"},
      {"--max-order 2.5", "--max-order: must be a whole number from 1 to 5"},
      {"--max-order 6", "--max-order: must be a whole number from 1 to 5"},
      {"--t-end 3bar", "--t-end:"},
      {"--t-end 0", "must be after t0"},
      {"--init sometimes", R"(--init: expected "steady" or "given", got "sometimes")"},
      {"--rtol", "--rtol: expects a value"},
  };
  for (const auto& [args, message] : bad) {
    r = testing::RunCli("run test.json -o b.csv " + args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/b.csv"));
  r = testing::RunCli("run --help", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) {
    EXPECT_NE(r.out.find(o.flag), std::string::npos) << o.flag << " missing from the usage:\n" << r.out;
    if (o.off_flag) {
      EXPECT_NE(r.out.find(o.off_flag), std::string::npos) << o.off_flag << " missing:\n" << r.out;
    }
  }
}

// The statistics JSON escapes the netlist's name (it comes from the file).
TEST(Cli, StatsJsonEscapesTheNetlistName) {
  testing::TempDir dir;
  dir.Write("test.json", std::string(R"({"name": "a \"quoted\"\tname",)") +
                             Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"])").substr(1));
  const auto r = testing::RunCli("run test.json -o a.csv --quiet --stats-json s.json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream js(dir.path() + "/s.json");
  const std::string text((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(R"("netlist": "a \"quoted\"\u0009name")"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("steps": )"), std::string::npos) << text;
}

TEST(Cli, RunWritesCsvWithHeaderAndSetOverrides) {
  testing::TempDir dir;
  dir.Write("test.json", R"({"name": "t", "parameters": {"P": "10 bar"},
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
                   "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
    "simulation": {"t_end": 1, "output_interval": 0.1, "init": "given"},
    "outputs": [{"name": "p", "var": "vol.a.p"}]})");
  const auto r = testing::RunCli("run test.json -o out.csv --set P=20bar --stats-json stats.json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  const auto rows = testing::ReadCsv(dir.path() + "/out.csv", &header);
  EXPECT_EQ(header, "time [s],p [Pa]");
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_NEAR(rows.back()[1], 20e5, 1e3);  // tau = 56 ms: charged to the overridden 20 bar
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/stats.json"));
  EXPECT_NE(r.out.find("KLU factorisations"), std::string::npos);
}

TEST(Cli, ComponentsListsTheCoreTypes) {
  const auto r = testing::RunCli("components");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* type : {"hydraulic.PressureSource", "hydraulic.Tank", "hydraulic.Volume", "hydraulic.LaminarRestriction",
                           "hydraulic.Orifice", "mechanical.Fixed", "mechanical.Mass", "mechanical.Spring",
                           "mechanical.Damper", "mechanical.ForceSource", "signal.Constant", "signal.Step",
                           "signal.Table"}) {
    EXPECT_NE(r.out.find(type), std::string::npos) << type;
  }
  const auto j = testing::RunCli("components --json");
  ASSERT_EQ(j.exit_code, 0);
  EXPECT_NE(j.out.find("\"unit\": \"m^3\""), std::string::npos);
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

/// 10 bar source -> laminar restriction -> 1 L volume, starting empty; `tail` adds the
/// simulation block and anything else.
std::string ChargeThroughRestriction(const std::string& tail) {
  return std::string(R"({
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
    )") + tail + "}";
}

// More accuracy than double precision can give: IDA fails; the message names
// the time and the variables with their components, exit code 3, no CSV. The source's
// flow is integrated only without the reduction (it is a dangling unknown).
TEST(CliErrors, SolverFailureNamesTimeVariablesAndComponents) {
  testing::TempDir dir;
  dir.Write("t.json", ChargeThroughRestriction(R"("simulation": {"t_end": 1, "output_interval": 0.1, "init": "given", "rtol": 1e-18,
                                              "atol": 1e-18})"));
  for (const std::string flags : {"", " --no-reduce"}) {
    const auto r = testing::RunCli("run t.json -o out.csv" + flags, dir.path());
    EXPECT_EQ(r.exit_code, 3) << r.out;
    EXPECT_NE(r.out.find("solver failure: IDA stopped at t = "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("src.q (component src)") != std::string::npos, !flags.empty()) << r.out;
    EXPECT_NE(r.out.find("(node r.b, vol.a)"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv"));
  }
}

TEST(Cli, OutputSelectionAndInitOverride) {
  testing::TempDir dir;
  dir.Write("t.json", ChargeThroughRestriction(R"("simulation": {"t_end": 0.1, "output_interval": 0.05, "init": "given"},
                                              "outputs": [{"name": "p", "var": "vol.a.p"}])"));
  auto r = testing::RunCli("run t.json -o a.csv --output r.a.q,p --t-end 0.2 --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  auto rows = testing::ReadCsv(dir.path() + "/a.csv", &header);
  EXPECT_EQ(header, "time [s],r.a.q [m^3/s],p [Pa]");
  EXPECT_EQ(rows.size(), 5u);
  EXPECT_NEAR(rows[0][1], 1e-11 * 10e5, 1e-12);  // given: p0 = 0, full flow at t = 0
  r = testing::RunCli("run t.json -o b.csv --init steady --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  rows = testing::ReadCsv(dir.path() + "/b.csv");
  EXPECT_NEAR(rows[0][1], 10e5, 1.0);  // steady: the volume starts at the source pressure
}

// Display units: the netlist's "unit" and --output NAME:UNIT convert the column and name it
// in the header; a unit of another dimension is bad input naming where it was given.
TEST(Cli, DisplayUnitsConvertTheColumnAndLabelTheHeader) {
  testing::TempDir dir;
  dir.Write("t.json", ChargeThroughRestriction(R"x("simulation": {"t_end": 0.1, "output_interval": 0.05, "init": "given"},
      "outputs": [{"name": "p", "var": "vol.a.p", "unit": "bar"}, "r.a.q", "der(vol.a.p)"])x"));
  auto r = testing::RunCli("run t.json -o a.csv --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  auto rows = testing::ReadCsv(dir.path() + "/a.csv", &header);
  EXPECT_EQ(header, "time [s],p [bar],r.a.q [m^3/s],der(vol.a.p) [Pa/s]");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[0][2], 1e-11 * 10e5, 1e-12);  // given: p0 = 0, full flow at t = 0
  const double p_bar = rows.back()[1];
  r = testing::RunCli("run t.json -o b.csv --quiet --output p:kPa,r.a.q:L/min,vol.a.p", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  rows = testing::ReadCsv(dir.path() + "/b.csv", &header);
  EXPECT_EQ(header, "time [s],p [kPa],r.a.q [L/min],vol.a.p [Pa]");
  EXPECT_NEAR(rows.back()[1], 100.0 * p_bar, 1e-6 * 100.0 * p_bar);
  EXPECT_NEAR(rows.back()[3], 1e5 * p_bar, 1e-6 * 1e5 * p_bar);
  EXPECT_NEAR(rows[0][2], 1e-11 * 10e5 * 60e3, 1e-6);
  r = testing::RunCli("run t.json -o c.csv --quiet --output vol.a.p:mm", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--output vol.a.p:mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected pressure"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/c.csv"));
  dir.Write("u.json", ChargeThroughRestriction(R"("simulation": {"t_end": 0.1, "init": "given"},
      "outputs": [{"name": "p", "var": "vol.a.p", "unit": "m"}])"));
  r = testing::RunCli("run u.json -o c.csv --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("outputs[0].unit"), std::string::npos) << r.out;
}

// A signal alias (no unit known: F_clamp is the lining's force signal) in a display unit: the
// value divided by the unit's SI scale (it failed with "invalid unit \"\"" before).
TEST(Cli, ASignalAliasTakesADisplayUnit) {
  testing::TempDir dir;
  const std::string netlist = std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json";
  auto r = testing::RunCli("run " + netlist + " -o a.csv --quiet --t-end 0.05 --output F_clamp", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  const auto n = testing::ReadCsv(dir.path() + "/a.csv", &header);
  EXPECT_EQ(header, "time [s],F_clamp");
  r = testing::RunCli("run " + netlist + " -o b.csv --quiet --t-end 0.05 --output F_clamp:kN", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto kn = testing::ReadCsv(dir.path() + "/b.csv", &header);
  EXPECT_EQ(header, "time [s],F_clamp [kN]");
  ASSERT_EQ(n.size(), kn.size());
  EXPECT_NEAR(kn.back()[1], n.back()[1] / 1e3, 1e-9 * std::abs(n.back()[1]));
  EXPECT_GT(kn.back()[1], 100.0);  // kN, applied
}

TEST(Cli, OutputsAllListsEveryUnknownAndAnEmptyListIsBadInput) {
  testing::TempDir dir;
  dir.Write("all.json", ChargeThroughRestriction(R"("simulation": {"t_end": 0.1, "init": "given"}, "outputs": "all")"));
  auto r = testing::RunCli("run all.json -o a.csv --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  testing::ReadCsv(dir.path() + "/a.csv", &header);
  EXPECT_EQ(header, "time [s],src.a.p [Pa],r.b.p [Pa],src.q [m^3/s]");  // the nodes by their first port
  dir.Write("none.json", ChargeThroughRestriction(R"("simulation": {"t_end": 0.1, "init": "given"}, "outputs": [])"));
  r = testing::RunCli("run none.json -o b.csv --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("outputs: empty"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// A pressure source driven by a signal directly on a volume is index 2 (V/beta dp/dt must
// follow the source's derivative): rejected at load time with the fix, not "IDACalcIC failed".
TEST(CliErrors, SignalDrivenPressureSourceOnAVolumeIsIndexTwoWithTheFix) {
  testing::TempDir dir;
  dir.Write("t.json", R"({
    "components": {"src": {"type": "hydraulic.PressureSource"},
                   "sig": {"type": "signal.Sine", "params": {"amplitude": "5 bar", "offset": "10 bar", "frequency": "1 Hz"}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}},
    "connections": [["src.a", "vol.a"], ["sig.y", "src.p_in"]],
    "simulation": {"t_end": 1, "init": "given"}})");
  const auto r = testing::RunCli("run t.json -o out.csv", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("index 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("node src.a.p (node src.a, vol.a)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Put a restriction"), std::string::npos) << r.out;
  // The same with a restriction in between runs.
  dir.Write("ok.json", R"({
    "components": {"src": {"type": "hydraulic.PressureSource"},
                   "sig": {"type": "signal.Sine", "params": {"amplitude": "5 bar", "offset": "10 bar", "frequency": "1 Hz"}},
                   "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-9}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"], ["sig.y", "src.p_in"]],
    "simulation": {"t_end": 1, "init": "given"}})");
  EXPECT_EQ(testing::RunCli("run ok.json -o out.csv", dir.path()).exit_code, 0);
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// No steady state exists (a flow source filling closed volumes): Newton and the
// pseudo-transient continuation both fail; the message names the nodes and the
// start-value parameters a user would give.
TEST(CliErrors, FailedSteadyStateNamesNodesAndStartValueParameters) {
  testing::TempDir dir;
  dir.Write("t.json", R"({
    "components": {"src": {"type": "hydraulic.FlowSource", "params": {"q": "1 l/min"}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
                   "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-12}},
                   "v2": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}},
    "connections": [["src.a", "vol.a", "r.a"], ["r.b", "v2.a"]],
    "simulation": {"t_end": 1, "init": "steady"}})");
  const auto r = testing::RunCli("run t.json -o out.csv", dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("steady-state initialisation at t = 0 s failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sum of q at node (src.a, vol.a, r.a)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("components.vol.params.p0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hydromech
