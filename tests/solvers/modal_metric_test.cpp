// The "resonance" metric (solvers/metrics.hpp, solvers/modal_metrics.hpp, docs/report.md):
// which pole it picks, on given poles and on a network with known modes, undefined without a
// linearisation, its bad inputs with their JSON paths, and the report command end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/linear_analysis.hpp"
#include "solvers/metrics.hpp"
#include "solvers/modal_metrics.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using solvers::MetricResult;
using solvers::MetricSpec;
using Kind = MetricSpec::Kind;
constexpr double kPi = std::numbers::pi;

MetricSpec Resonance(const std::string& name, const std::string& at = "steady", const std::string& unit = "Hz") {
  MetricSpec m;
  m.name = name;
  m.path = "metrics." + name;
  m.kind = Kind::kResonance;
  m.at = at;
  m.unit = unit;
  return m;
}

solvers::Series Empty(double t0 = 0.0, double t_end = 10.0) {
  solvers::Series s;
  s.t = {t0, t_end};
  return s;
}

std::map<std::string, core::Quantity> Params() { return {{"t_stop", core::ParseQuantity("4 s")}}; }

solvers::Pole PoleOf(double f_n, double zeta) {
  const double w = 2.0 * kPi * f_n;
  solvers::Pole p;
  p.p = solvers::Complex(-zeta * w, w * std::sqrt(std::max(0.0, 1.0 - zeta * zeta)));
  p.f_n = f_n;
  p.zeta = zeta;
  return p;
}

// Poles sorted by |p| as solvers::Poles gives them: a real pole, a well-damped mode, a
// resonance at 12 Hz, one at 40 Hz.
std::vector<solvers::Pole> GivenPoles() {
  solvers::Pole real;
  real.p = solvers::Complex(-3.0, 0.0);
  real.f_n = 3.0 / (2.0 * kPi);
  real.zeta = 1.0;
  return {real, PoleOf(2.0, 0.7), PoleOf(12.0, 0.05), PoleOf(40.0, 0.2)};
}

TEST(ResonanceMetric, PicksTheLowestLightlyDampedComplexPole) {
  std::vector<std::optional<double>> asked;
  const solvers::PolesAt poles_at = [&](std::optional<double> t) {
    asked.push_back(t);
    return GivenPoles();
  };
  std::vector<MetricSpec> m{Resonance("f_default"), Resonance("f_damped"), Resonance("f_above"),
                            Resonance("zeta_line", "t_stop + 1 s", "1"), Resonance("f_none", "t0"),
                            Resonance("f_khz", "steady", "kHz")};
  m[1].max_zeta = "0.8";       // the 2 Hz mode (zeta 0.7) now counts
  m[2].f_min = "20 Hz";        // above the 12 Hz one
  m[3].value = "zeta";         // the 12 Hz mode's damping ratio, at t = 5 s
  m[4].max_zeta = "0.01";      // none so lightly damped
  m[4].min = "1 Hz";           // a limit: an undefined figure fails it
  const std::vector<MetricResult> r = solvers::EvaluateMetrics(m, Empty(), Params(), poles_at);
  EXPECT_DOUBLE_EQ(r[0].value, 12.0);
  EXPECT_DOUBLE_EQ(r[1].value, 2.0);
  EXPECT_DOUBLE_EQ(r[2].value, 40.0);
  EXPECT_DOUBLE_EQ(r[3].value, 0.05);
  EXPECT_TRUE(std::isnan(r[4].value));
  EXPECT_EQ(r[4].status, MetricResult::Status::kUndefined);
  EXPECT_NE(r[4].note.find("no complex pole with zeta < 0.01 among the 4 poles at t = 0 s"), std::string::npos)
      << r[4].note;
  EXPECT_DOUBLE_EQ(r[5].display, 0.012);
  ASSERT_EQ(asked.size(), 6u);
  EXPECT_FALSE(asked[0].has_value());  // "steady"
  ASSERT_TRUE(asked[3].has_value());
  EXPECT_DOUBLE_EQ(*asked[3], 5.0);  // t_stop + 1 s
  ASSERT_TRUE(asked[4].has_value());
  EXPECT_DOUBLE_EQ(*asked[4], 0.0);  // t0
  EXPECT_FALSE(solvers::AllLimitsMet(r));
}

TEST(ResonanceMetric, UndefinedWithoutALinearisationOrWhenItFails) {
  std::vector<MetricSpec> m{Resonance("f_line")};
  m[0].max = "100 Hz";
  std::vector<MetricResult> r = solvers::EvaluateMetrics(m, Empty(), Params());
  EXPECT_TRUE(std::isnan(r[0].value));
  EXPECT_EQ(r[0].status, MetricResult::Status::kUndefined);
  EXPECT_NE(r[0].note.find("no linearisation here"), std::string::npos) << r[0].note;
  r = solvers::EvaluateMetrics(m, Empty(), Params(), [](std::optional<double>) -> std::vector<solvers::Pole> {
    throw core::SolverError("no steady state");
  });
  EXPECT_EQ(r[0].status, MetricResult::Status::kUndefined);
  EXPECT_NE(r[0].note.find("the linearisation at the steady state failed: no steady state"), std::string::npos)
      << r[0].note;
}

TEST(ResonanceMetric, BadFieldsAreBadInputNamingTheirPath) {
  const auto expect = [](MetricSpec m, const std::string& message) {
    try {
      solvers::CheckMetrics({m}, {"v"}, Params(), 0.0, 10.0);
      ADD_FAILURE() << "accepted; expected " << message;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect(Resonance("a", "steadyy"), "metrics.a.at:");
  expect(Resonance("b", "2 bar"), "metrics.b.at: expected");
  expect(Resonance("c", "-1 s"), "metrics.c.at: -1 s is before t0 = 0 s");
  MetricSpec zeta = Resonance("d");
  zeta.max_zeta = "-0.1";
  expect(zeta, "metrics.d.max_zeta: expected a damping ratio >= 0, got \"-0.1\"");
  MetricSpec f_min = Resonance("e");
  f_min.f_min = "2 s";
  expect(f_min, "metrics.e.f_min: expected");
  expect(Resonance("f", "steady", "bar"), "metrics.f.unit: a resonance's f_n is a frequency");
  MetricSpec value = Resonance("g", "steady", "Hz");
  value.value = "omega";
  expect(value, "metrics.g.value: a resonance gives \"f_n\" (the default) or \"zeta\"");
  value.value = "zeta";
  expect(value, "metrics.g.unit: a resonance's damping ratio is dimensionless");
  MetricSpec limit = Resonance("h");
  limit.max = "3 ms";
  expect(limit, "metrics.h.max: expected");
  // Good ones pass the check (undefined there: no linearisation before the run).
  MetricSpec good = Resonance("i", "t_stop - 10 ms");
  good.max_zeta = "0.3";
  good.f_min = "1 Hz";
  EXPECT_NO_THROW(solvers::CheckMetrics({good}, {"v"}, Params(), 0.0, 10.0));
}

// Two mass-spring-dampers on a wall: k1 = 4 kN/m, m1 = 1 kg, d1 = 20 N s/m (w = 63.2 rad/s,
// zeta = 0.158) and k2 = 100 N/m, m2 = 1 kg, d2 = 15 N s/m (w = 10 rad/s, zeta = 0.75).
constexpr const char* kOscillators = R"json({
  "name": "oscillators",
  "parameters": {"k1": "4 kN/m", "m1": "1 kg", "f_max": "12 Hz"},
  "components": {
    "F": {"type": "signal.Constant", "params": {"k": 0}},
    "force": {"type": "mechanical.ForceSource"},
    "wall": {"type": "mechanical.Fixed"},
    "k1": {"type": "mechanical.Spring", "params": {"c": "k1"}},
    "d1": {"type": "mechanical.Damper", "params": {"d": 20}},
    "m1": {"type": "mechanical.Mass", "params": {"m": "m1"}},
    "k2": {"type": "mechanical.Spring", "params": {"c": "100 N/m"}},
    "d2": {"type": "mechanical.Damper", "params": {"d": 15}},
    "m2": {"type": "mechanical.Mass", "params": {"m": "1 kg"}}
  },
  "connections": [["F.y", "force.F_in"], ["wall.flange", "k1.a", "d1.a", "k2.a", "d2.a"],
                  ["k1.b", "d1.b", "m1.flange", "force.flange"], ["k2.b", "d2.b", "m2.flange"]],
  "simulation": {"t_end": 1, "output_interval": "10 ms", "init": "steady"},
  "outputs": [{"name": "x1", "var": "m1.flange.s"}],
  "metrics": {
    "f_1": {"kind": "resonance", "at": "steady", "unit": "Hz", "max": "f_max", "doc": "sqrt(k1/m1)/(2 pi)"},
    "zeta_1": {"kind": "resonance", "at": "steady", "value": "zeta"},
    "f_2": {"kind": "resonance", "at": "0.5 s", "max_zeta": 0.8, "unit": "Hz"},
    "f_none": {"kind": "resonance", "f_min": "20 Hz", "unit": "Hz"}
  }
})json";

TEST(ResonanceMetric, MassSpringDamperOfANetlist) {
  const netlists::LoadedNetlist net = testing::Load(kOscillators);
  const solvers::SimulationOptions opt = testing::OptionsOf(net);
  solvers::Series s;
  s.t = {opt.t0, opt.t_end};
  int linearisations = 0;
  const solvers::PolesAt inner = solvers::PolesAtFn(*net.network, opt);
  const auto counted = [&](std::optional<double> t) {
    ++linearisations;
    return inner(t);
  };
  const std::vector<MetricResult> r = solvers::EvaluateMetrics(net.metrics, s, net.parameters, counted);
  ASSERT_EQ(r.size(), 4u);
  const double w1 = std::sqrt(4000.0), w2 = 10.0;
  EXPECT_NEAR(r[0].value, w1 / (2 * kPi), 1e-3 * w1 / (2 * kPi));
  EXPECT_EQ(r[0].status, MetricResult::Status::kPass);  // 10.07 Hz <= 12 Hz
  EXPECT_NEAR(r[1].value, 20.0 / (2.0 * w1), 1e-6);
  EXPECT_NEAR(r[2].value, w2 / (2 * kPi), 1e-3 * w2 / (2 * kPi));  // at t = 0.5 s of a run: the same (linear)
  EXPECT_TRUE(std::isnan(r[3].value));
  EXPECT_EQ(linearisations, 4);
  // A stiffer spring through the parameters: f = sqrt(k/m)/(2 pi).
  const netlists::LoadedNetlist stiff = testing::Load(kOscillators, {netlists::ParseOverride("k1=16kN/m")});
  const std::vector<MetricResult> r2 =
      solvers::EvaluateMetrics(stiff.metrics, s, stiff.parameters, solvers::PolesAtFn(*stiff.network, opt));
  EXPECT_NEAR(r2[0].value, std::sqrt(16000.0) / (2 * kPi), 1e-3 * r2[0].value);
  EXPECT_EQ(r2[0].status, MetricResult::Status::kFail);  // 20.1 Hz > 12 Hz
}

TEST(ResonanceMetric, EachOperatingPointIsComputedOnce) {
  const netlists::LoadedNetlist net = testing::Load(kOscillators);
  const solvers::PolesAt poles_at = solvers::PolesAtFn(*net.network, testing::OptionsOf(net));
  const std::vector<solvers::Pole> a = poles_at(0.25), b = poles_at(0.25), c = poles_at(std::nullopt);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].p, b[1].p);
  EXPECT_NEAR(std::abs(c[1].p), std::sqrt(4000.0), 1e-6);
  EXPECT_THROW(poles_at(-1.0), core::InputError);
}

// The states of the run at the resonances' times are kept while it runs, not simulated again.
TEST(ResonanceMetric, TheRunKeepsItsStatesAtTheResonancesTimes) {
  netlists::LoadedNetlist osc = testing::Load(kOscillators);
  osc.metrics.push_back(Resonance("f_later", "f_1 * 1 s^2"));  // names an earlier metric: known after the run
  const std::vector<double> times = solvers::ResonanceTimes(osc.metrics, osc.parameters, 0.0, 1.0);
  ASSERT_EQ(times.size(), 1u);  // f_2 at 0.5 s; the others at the steady state or after the run
  EXPECT_DOUBLE_EQ(times[0], 0.5);
  // Charging a volume through an orifice: the linearisation depends on the state.
  const netlists::LoadedNetlist net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
      "o": {"type": "hydraulic.Orifice", "params": {"d": "0.5 mm"}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
    },
    "connections": [["src.a", "o.a"], ["o.b", "vol.a"]],
    "simulation": {"t_end": 1, "init": "given"}
  })");
  solvers::RunStates states(times);
  const int n = net.network->size();
  const std::vector<double> zeros(n, 0.0), nans(n, std::nan(""));
  states.Offer(0.49, zeros.data(), zeros.data(), n);
  states.Offer(0.1 * 5, nans.data(), zeros.data(), n);  // on the output grid: 0.5 to rounding
  std::vector<double> y, yp;
  EXPECT_FALSE(states.Find(0.49, y, yp));
  ASSERT_TRUE(states.Find(0.5, y, yp));
  EXPECT_TRUE(std::isnan(y[0]));
  // The kept state is linearised (a NaN state has no Jacobian); another time is simulated to.
  const solvers::PolesAt poles_at = solvers::PolesAtFn(*net.network, testing::OptionsOf(net), &states);
  EXPECT_THROW(poles_at(0.5), core::SolverError);
  EXPECT_EQ(poles_at(0.49).size(), 1u);
}

TEST(ResonanceMetric, ReportCommandComputesIt) {
  testing::TempDir dir;
  dir.Write("osc.json", kOscillators);
  auto r = testing::RunCli("report osc.json -o run.csv --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("10.07 Hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1.592 Hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("undefined"), std::string::npos) << r.out;
  const std::string json = dir.Read("run.report.json");
  EXPECT_NE(json.find("no complex pole with zeta < 0.5 and f_n >= 20 Hz"), std::string::npos) << json;
  // The earlier result: the network is still there to linearise.
  r = testing::RunCli("report osc.json --from run.csv --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("10.07 Hz"), std::string::npos) << r.out;
  // A bad field is bad input before the run, with its path.
  std::string bad = kOscillators;
  bad.replace(bad.find("\"max_zeta\": 0.8"), 15, "\"max_zeta\": -1");
  dir.Write("bad.json", bad);
  r = testing::RunCli("report bad.json -o bad.csv", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("metrics.f_2.max_zeta: expected a damping ratio >= 0"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/bad.csv"));
}

}  // namespace
}  // namespace hydromech
