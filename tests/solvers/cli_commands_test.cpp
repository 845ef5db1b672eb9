// The user's desk: --help from the option tables, "did you mean", vars, check and plot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/suggest.hpp"
#include "tests/test_support.hpp"

namespace hydromech {
namespace {

using testing::RunCli;
using testing::TempDir;

const char* kCharge = R"({"name": "charge",
  "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                 "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
                 "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
  "simulation": {"t_end": 0.2, "output_interval": 0.01, "init": "given"},
  "outputs": [{"name": "p", "var": "vol.a.p", "unit": "bar"}, "r.a.q"]})";

TEST(Suggest, NearestNamesWithinASmallDistance) {
  EXPECT_EQ(core::EditDistance("PressureSorce", "PressureSource"), 1);
  EXPECT_EQ(core::EditDistance("rtlo", "rtol"), 1);  // a swap of neighbours
  EXPECT_EQ(core::DidYouMean("hydraulic.PressureSorce", {"hydraulic.PressureSource", "hydraulic.Tank"}),
            " (did you mean 'hydraulic.PressureSource'?)");
  EXPECT_EQ(core::DidYouMean("PressureSource", {"hydraulic.PressureSource"}),
            " (did you mean 'hydraulic.PressureSource'?)");  // the domain left out
  EXPECT_EQ(core::DidYouMean("zzzz", {"rtol", "atol"}), "");
  EXPECT_EQ(core::DidYouMean("xtol", {"rtol", "atol"}), " (did you mean 'rtol' or 'atol'?)");
}

TEST(CliDesk, EveryCommandHasHelpFromItsTable) {
  for (const char* command : {"run", "report", "check", "vars", "plot", "components", "linearize", "freqresp"}) {
    const auto r = RunCli(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.out;
    EXPECT_NE(r.out.find(std::string("usage: hydromech ") + command), std::string::npos) << r.out;
  }
  const auto run = RunCli("run --help");
  EXPECT_NE(run.out.find("--output A,B:UNIT"), std::string::npos);
  EXPECT_NE(run.out.find("--rtol"), std::string::npos);  // the simulation flags, from their table
  const auto top = RunCli("--help");
  EXPECT_NE(top.out.find("hydromech vars NETLIST"), std::string::npos) << top.out;
}

TEST(CliDesk, DidYouMeanForTypesPortsParametersOptionsAndCommands) {
  TempDir dir;
  std::string text = kCharge;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::pair<std::string, std::string> cases[] = {
      {with("hydraulic.PressureSource", "hydraulic.PressureSorce"), "did you mean 'hydraulic.PressureSource'?"},
      {with("\"G\": 1e-11", "\"g\": 1e-11"), "did you mean 'G'?"},
      {with("[\"r.b\", \"vol.a\"]", "[\"r.b\", \"vol.aa\"]"), "did you mean 'a'?"},
      {with("[\"r.b\", \"vol.a\"]", "[\"r.b\", \"voll.a\"]"), "did you mean 'vol'?"},
      {with("\"output_interval\"", "\"output_intreval\""), "did you mean 'output_interval'?"},
      {with("\"var\": \"vol.a.p\"", "\"var\": \"vol.a.pp\""), "did you mean 'p'?"},
  };
  for (const auto& [netlist, expected] : cases) {
    dir.Write("t.json", netlist);
    const auto r = RunCli("check t.json", dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
  dir.Write("t.json", kCharge);
  auto r = RunCli("run t.json --rtoll 1e-4", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("did you mean '--rtol'?"), std::string::npos) << r.out;
  r = RunCli("rn t.json", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("did you mean 'run'?"), std::string::npos) << r.out;
  r = RunCli("run t.json --set PP=1bar", dir.path());
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliDesk, VarsListsEveryProbeWithItsUnitAndKind) {
  TempDir dir;
  dir.Write("t.json", kCharge);
  const auto r = RunCli("vars t.json --json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* row : {R"("name": "p", "unit": "bar", "kind": "alias")",
                          R"("name": "vol.a.p", "unit": "Pa", "kind": "across")",
                          R"("name": "r.a.q", "unit": "m^3/s", "kind": "through")",
                          R"("name": "src.q", "unit": "m^3/s", "kind": "internal")",
                          R"x("name": "der(vol.a.p)", "unit": "Pa/s", "kind": "derivative")x"}) {
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
  }
  // Every listed name is accepted by --output.
  const auto text = RunCli("vars t.json", dir.path());
  EXPECT_NE(text.out.find("der(vol.a.p)"), std::string::npos);
  const auto run = RunCli("run t.json -o all.csv --quiet --output 'p,vol.a.p,r.a.q,src.q,der(vol.a.p),src.a.q'", dir.path());
  EXPECT_EQ(run.exit_code, 0) << run.out;
}

TEST(CliDesk, CheckLoadsWithoutSimulating) {
  TempDir dir;
  dir.Write("t.json", kCharge);
  auto r = RunCli("check t.json --t-end 1e9", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("3 unknowns (1 differential, 2 algebraic)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/t.csv"));
  r = RunCli("check t.json --rtol -1", dir.path());  // the settings are checked too
  EXPECT_EQ(r.exit_code, 2) << r.out;
  // A floating volume: the structural check names it.
  dir.Write("f.json", R"({"components": {"v": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
                                        "w": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}},
                         "connections": [["v.a", "w.a"]]})");
  r = RunCli("check f.json", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;  // two volumes on a node: determined (a closed volume)
  const auto rb = RunCli("check " + std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json");
  EXPECT_EQ(rb.exit_code, 0) << rb.out;
  EXPECT_NE(rb.out.find("17 unknowns"), std::string::npos) << rb.out;
}

TEST(CliDesk, PlotDrawsPanelsInDisplayUnitsAndOverlaysFiles) {
  TempDir dir;
  dir.Write("t.json", kCharge);
  ASSERT_EQ(RunCli("run t.json -o a.csv --quiet --output p,r.a.q,src.q", dir.path()).exit_code, 0);
  ASSERT_EQ(RunCli("run t.json -o b.csv --quiet --output p,r.a.q,src.q --set src.p=20bar", dir.path()).exit_code, 0);
  auto r = RunCli("plot a.csv b.csv --y p:kPa --y r.a.q:L/min+src.q:L/min -o ab.png --title cmp --gnuplot ab.gp",
                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir.path() + "/ab.gp");
  const std::string gp((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(gp.find("set xlabel 'time [s]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set ylabel 'p [kPa]'"), std::string::npos) << gp;  // the column is in bar: / 0.01
  EXPECT_NE(gp.find("($2/0.01) with lines lw 1.5 title 'p (a)'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'p (b)'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set ylabel 'r.a.q, src.q [L/min]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("($3/1.6666666666666667e-05)"), std::string::npos) << gp;
  EXPECT_GT(std::filesystem::file_size(dir.path() + "/ab.png"), 5000u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/ab.png.tmp"));
  r = RunCli("plot a.csv --y p:mm -o x.png", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("expected pressure"), std::string::npos) << r.out;
  r = RunCli("plot a.csv --y q -o x.png", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no column 'q'"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/x.png"));
}

}  // namespace
}  // namespace hydromech
