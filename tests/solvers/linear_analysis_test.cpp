// Linear analysis (solvers/linear_analysis, hydromech linearize / freqresp) on circuits
// with closed-form transfer functions and poles.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "components/hydraulic/orifice.hpp"
#include "linear_test_support.hpp"

namespace hydromech {
namespace {

using solvers::Complex;
using testing::LinearizeNetlist;
using testing::RunCli;
using testing::Siso;
using testing::TempDir;

constexpr double kPi = std::numbers::pi;

// A volume charged through a laminar restriction: p/u = 1/(1 + s tau), tau = V/(G beta).
std::string Rc(const std::string& source = R"("u": {"type": "signal.Constant", "params": {"k": "50 bar"}},
    "src": {"type": "hydraulic.PressureSource"},)",
               const std::string& extra_connection = R"(["u.y", "src.p_in"], )") {
  return R"({
  "name": "rc",
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "components": {)" + source + R"(
    "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}
  },
  "connections": [)" + extra_connection + R"(["src.a", "r.a"], ["r.b", "vol.a"]],
  "outputs": [{"name": "p", "var": "vol.a.p"}, {"name": "q_out", "var": "r.b.q", "scale": -1}]
})";
}
constexpr double kTau = 1e-3 / (1e-11 * 1.8e9);

TEST(LinearAnalysis, RcCircuitTransferFunctionsAndPole) {
  const auto l = LinearizeNetlist(Rc(), {"u.y"}, {"vol.a.p", "r.a.q", "der(vol.a.p)"});
  const std::vector<double> f = solvers::LogFrequencies(0.01, 1000.0, 25);
  const auto G = solvers::FrequencyResponse(l.sys, f);
  for (size_t i = 0; i < f.size(); ++i) {
    const Complex s(0.0, 2.0 * kPi * f[i]);
    const Complex p = 1.0 / (1.0 + s * kTau);
    EXPECT_LE(std::abs(G[i][0][0] - p), 1e-10 * std::abs(p)) << f[i] << " Hz";
    const Complex q = 1e-11 * (1.0 - p);  // flow into the restriction at a
    EXPECT_LE(std::abs(G[i][1][0] - q), 1e-10 * std::abs(q)) << f[i] << " Hz";
    EXPECT_LE(std::abs(G[i][2][0] - s * p), 1e-10 * std::abs(s * p)) << f[i] << " Hz";
  }
  const auto poles = solvers::Poles(l.sys);
  ASSERT_EQ(poles.size(), 1u);
  EXPECT_NEAR(poles[0].p.real(), -1.0 / kTau, 1e-10 / kTau);
  EXPECT_EQ(poles[0].p.imag(), 0.0);
  EXPECT_NEAR(poles[0].zeta, 1.0, 1e-12);
}

TEST(LinearAnalysis, MassSpringDamperPoles) {
  const auto l = LinearizeNetlist(R"({
    "components": {
      "F": {"type": "signal.Constant", "params": {"k": 0}},
      "force": {"type": "mechanical.ForceSource"},
      "wall": {"type": "mechanical.Fixed"},
      "k": {"type": "mechanical.Spring", "params": {"c": "4 kN/m"}},
      "d": {"type": "mechanical.Damper", "params": {"d": 20}},
      "m": {"type": "mechanical.Mass", "params": {"m": "1 kg"}}
    },
    "connections": [["F.y", "force.F_in"], ["wall.flange", "k.a", "d.a"], ["k.b", "d.b", "m.flange", "force.flange"]]
  })",
                                  {"F.y"}, {"m.flange.s"});
  const auto poles = solvers::Poles(l.sys);
  ASSERT_EQ(poles.size(), 1u);
  const double w0 = std::sqrt(4000.0), zeta = 20.0 / (2.0 * w0);
  EXPECT_NEAR(poles[0].f_n, w0 / (2 * kPi), 1e-9 * w0);
  EXPECT_NEAR(poles[0].zeta, zeta, 1e-9);
  // Static compliance 1/k, and x/F = 1/(m s^2 + d s + k).
  const std::vector<double> f{0.01, 10.0, 100.0};
  const auto g = Siso(l.sys, f);
  for (size_t i = 0; i < f.size(); ++i) {
    const Complex s(0.0, 2.0 * kPi * f[i]);
    const Complex want = 1.0 / (s * s + 20.0 * s + 4000.0);
    EXPECT_LE(std::abs(g[i] - want), 1e-9 * std::abs(want));
  }
}

TEST(LinearAnalysis, QzFallbackForARankDeficientE) {
  // x0' + x1' = -x0, 0 = x0 - x1: 2 x0' = -x0, one pole at -1/2.
  solvers::DescriptorSystem s;
  s.n = 2;
  s.col_ptr = {0, 2, 4};
  s.row_index = {0, 1, 0, 1};
  s.E = {1.0, 0.0, 1.0, 0.0};
  s.A = {-1.0, 1.0, 0.0, -1.0};
  s.nominal = {1.0, 1.0};
  const auto poles = solvers::Poles(s);
  ASSERT_EQ(poles.size(), 1u);
  EXPECT_NEAR(poles[0].p.real(), -0.5, 1e-12);
}

TEST(LinearAnalysis, PhaseUnwrapping) {
  std::vector<Complex> g;
  for (int i = 0; i <= 100; ++i) g.push_back(std::polar(1.0, -0.1 * i));  // down to -10 rad
  const auto ph = solvers::UnwrappedPhaseDeg(g);
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(ph[i], -0.1 * i * 180.0 / kPi, 1e-9);
}

TEST(LinearAnalysis, OperatingPointAtTimeOfASimulation) {
  // Charging through an orifice: the linearisation at t = T uses the conductance of the
  // orifice at the simulated pressure drop, the steady one the laminar slope at dp = 0.
  const std::string json = R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "u": {"type": "signal.Step", "params": {"offset": 0, "height": "100 bar", "t_step": 0.0}},
      "src": {"type": "hydraulic.PressureSource"},
      "o": {"type": "hydraulic.Orifice", "params": {"d": "0.5 mm"}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
    },
    "connections": [["u.y", "src.p_in"], ["src.a", "o.a"], ["o.b", "vol.a"]],
    "simulation": {"t_end": 1, "rtol": 1e-9, "atol": 1e-9, "init": "given"}
  })";
  const double T = 0.2;
  const auto l = LinearizeNetlist(json, {"u.y"}, {"vol.a.p"}, T);
  EXPECT_EQ(l.sys.t, T);
  const core::Network& net = *l.net.network;
  const double p = l.sys.y[net.FindProbe("vol.a.p").index];
  EXPECT_GT(p, 10e5);
  EXPECT_LT(p, 99e5);
  const double dp = 100e5 - p, h = 1e-3 * dp, mu = 876 * 46e-6, area = kPi / 4 * 0.5e-3 * 0.5e-3;
  const double g = (hydraulic::OrificeFlow(dp + h, area, 876.0, mu, 0.611, 0.137) -
                    hydraulic::OrificeFlow(dp - h, area, 876.0, mu, 0.611, 0.137)) / (2 * h);
  const auto poles = solvers::Poles(l.sys);
  ASSERT_EQ(poles.size(), 1u);
  EXPECT_NEAR(poles[0].p.real(), -g * 1.8e9 / 1e-3, 1e-6 * g * 1.8e9 / 1e-3);
}

TEST(LinearizeCli, WritesTheDescriptorSystemAndPoles) {
  TempDir dir;
  const std::string netlist = dir.Write("rc.json", Rc());
  const auto r = RunCli("linearize " + netlist + " --input u.y --output p -o lin.json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir.path() + "/lin.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["n"], 4);  // src.a.p, vol.a.p (node pressures), u.y, src.q
  EXPECT_EQ(j["operating_point"], "steady");
  ASSERT_EQ(j["poles"].size(), 1u);
  EXPECT_NEAR(j["poles"][0]["re"].get<double>(), -1.0 / kTau, 1e-8 / kTau);
  EXPECT_NEAR(j["poles"][0]["f_n_Hz"].get<double>(), 1.0 / (2 * kPi * kTau), 1e-8 / kTau);
  // E dx/dt = A x + B u: the volume's row has E = V/beta, A = -G and +G.
  bool found = false;
  for (const auto& t : j["E"]["triplets"]) found |= std::abs(t[2].get<double>() - 1e-3 / 1.8e9) < 1e-20;
  EXPECT_TRUE(found);
  EXPECT_EQ(j["B"]["triplets"].size(), 1u);
  EXPECT_EQ(j["C"]["triplets"].size(), 1u);
  EXPECT_EQ(j["input"]["kind"], "signal");
}

TEST(FreqrespCli, CsvAndPlotMatchTheClosedForm) {
  TempDir dir;
  const std::string netlist = dir.Write("rc.json", Rc());
  const auto r = RunCli("freqresp " + netlist + " --input u.y --output p --f-min 0.1 --f-max 100 --points 31" +
                            " -o bode.csv --plot bode.png",
                        dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  const auto rows = testing::ReadCsv(dir.path() + "/bode.csv", &header);
  EXPECT_EQ(header, "f_Hz [Hz],magnitude [Pa per unit of u.y],magnitude_dB [dB re 1 Pa per unit of u.y],"
                    "phase_deg [deg],real [Pa per unit of u.y],imag [Pa per unit of u.y]");
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_DOUBLE_EQ(rows.front()[0], 0.1);
  EXPECT_DOUBLE_EQ(rows.back()[0], 100.0);
  for (const auto& row : rows) {
    const Complex want = 1.0 / (1.0 + Complex(0.0, 2 * kPi * row[0] * kTau));
    EXPECT_NEAR(row[1], std::abs(want), 1e-9);
    EXPECT_NEAR(row[2], 20 * std::log10(std::abs(want)), 1e-7);
    EXPECT_NEAR(row[3], std::arg(want) * 180 / kPi, 1e-7);
    EXPECT_NEAR(row[4], want.real(), 1e-9);
    EXPECT_NEAR(row[5], want.imag(), 1e-9);
  }
  EXPECT_TRUE(std::filesystem::file_size(dir.path() + "/bode.png") > 1000);
  // An alias with a scale: q_out = -r.b.q, the flow into the volume.
  const auto r2 = RunCli("freqresp " + netlist + " --input u.y --output q_out --f-min 1 --f-max 10 --points 2 -o q.csv",
                         dir.path());
  ASSERT_EQ(r2.exit_code, 0) << r2.out;
  const auto q = testing::ReadCsv(dir.path() + "/q.csv");
  const Complex s(0.0, 2 * kPi);
  EXPECT_NEAR(q[0][4], (1e-11 * s * kTau / (1.0 + s * kTau)).real(), 1e-20);
}

// Display units: --output p:bar --input u.y:bar (a pressure set-point signal in Pa) gives
// the same ratio; --output p:kPa per 1 Pa of signal is 1e-3 of it, the header says so.
TEST(FreqrespCli, DisplayUnitsScaleTheGainAndNameIt) {
  TempDir dir;
  const std::string netlist = dir.Write("rc.json", Rc());
  auto r = RunCli("freqresp " + netlist + " --input u.y:bar --output p:bar --frequencies 1 -o a.csv", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::string header;
  auto rows = testing::ReadCsv(dir.path() + "/a.csv", &header);
  const double want = std::abs(1.0 / (1.0 + Complex(0.0, 2 * kPi * kTau)));
  EXPECT_NEAR(rows[0][1], want, 1e-9);
  EXPECT_NE(header.find("magnitude_dB [dB re 1 bar per 1 bar of u.y]"), std::string::npos) << header;
  r = RunCli("freqresp " + netlist + " --input u.y --output p:kPa --frequencies 1 -o b.csv", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  rows = testing::ReadCsv(dir.path() + "/b.csv", &header);
  EXPECT_NEAR(rows[0][1], 1e-3 * want, 1e-12);
  EXPECT_NE(header.find("magnitude [kPa per unit of u.y]"), std::string::npos) << header;
  r = RunCli("freqresp " + netlist + " --input u.y --output p:mm --frequencies 1 -o c.csv", dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--output p:mm"), std::string::npos) << r.out;
}

TEST(FreqrespCli, ASourceParameterAsInput) {
  // The pressure source's p (no signal input) and a flow source's q, through the parameter route:
  // the same response as the signal; D of a through output of the source itself.
  TempDir dir;
  const std::string netlist = dir.Write(
      "rc.json", Rc(R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "50 bar"}},)", ""));
  const auto r = RunCli("freqresp " + netlist + " --input src.p --output p --f-min 1 --f-max 10 --points 2 -o b.csv",
                        dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto rows = testing::ReadCsv(dir.path() + "/b.csv");
  const Complex want = 1.0 / (1.0 + Complex(0.0, 2 * kPi * kTau));
  EXPECT_NEAR(rows[0][4], want.real(), 1e-9);
  EXPECT_NEAR(rows[0][5], want.imag(), 1e-9);

  const auto flow_netlist = [](const std::string& element, const std::string& b_side) {
    return R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "fs": {"type": "hydraulic.FlowSource", "params": {"q": "1 L/min"}},
      )" + element + R"(,
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["fs.a", "r.a"], [")" + b_side + R"(", "tank.a"]]
  })";
  };
  const std::string flow =
      dir.Write("flow.json", flow_netlist(R"("r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-10}})", "r.b"));
  const auto r2 = RunCli("linearize " + flow + " --input fs.q --output fs.a.q -o lin.json", dir.path());
  ASSERT_EQ(r2.exit_code, 0) << r2.out;
  std::ifstream in(dir.path() + "/lin.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["input"]["kind"], "parameter");
  EXPECT_NEAR(j["D"][0][0].get<double>(), -1.0, 1e-9);  // through(a) = -q
  const auto r3 = RunCli("freqresp " + flow + " --input fs.q --output fs.a.p --f-min 1 --f-max 2 --points 2 -o p.csv",
                         dir.path());
  ASSERT_EQ(r3.exit_code, 0) << r3.out;
  EXPECT_NEAR(testing::ReadCsv(dir.path() + "/p.csv")[0][4], 1e10, 1e2);  // p = q / G
  // A parameter that enters nonlinearly is refused.
  const std::string orifice = dir.Write(
      "orifice.json", Rc(R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "50 bar"}},
      "o": {"type": "hydraulic.Orifice", "params": {"d": "1 mm"}},
      "p2": {"type": "hydraulic.PressureSource", "params": {"p": "20 bar"}},
      "tank": {"type": "hydraulic.Tank"},)",
                         R"(["p2.a", "o.a"], ["o.b", "tank.a"], )"));
  const auto r4 = RunCli("linearize " + orifice + " --input o.d --output p", dir.path());
  EXPECT_EQ(r4.exit_code, 2) << r4.out;
  EXPECT_NE(r4.out.find("enters the equations nonlinearly"), std::string::npos) << r4.out;
}

TEST(LinearCli, BadInputExitsWithCode2) {
  TempDir dir;
  const std::string netlist = dir.Write("rc.json", Rc());
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"linearize rc.json --input nothing.y --output p", "--input 'nothing.y': expected a signal"},
      {"linearize rc.json --input vol.V --output p", "the parameter has no effect on the equations here"},
      {"linearize rc.json --input u.y --output vol.b.p", "--output: output 'vol.b.p'"},
      {"linearize rc.json --output p", "missing --input"},
      {"freqresp rc.json --input u.y --output p --f-max 10 -o x.csv", "--f-min and --f-max are required"},
      {"freqresp rc.json --input u.y --output p --f-min 10 --f-max 1 -o x.csv", "--f-max: must be above --f-min"},
      {"freqresp rc.json --input u.y --output p --f-min 1 --f-max 10", "missing -o bode.csv"},
      {"linearize rc.json --input u.y --output p --at soon", "--at:"},
  };
  for (const Case& c : cases) {
    const auto r = RunCli(c.args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/x.csv"));
}

}  // namespace
}  // namespace hydromech
