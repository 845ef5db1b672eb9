// Metrics of a run (solvers/metrics.hpp) on series with known answers, their checks
// before a run, and the report command end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/metrics.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using solvers::MetricResult;
using solvers::MetricSpec;
using Kind = MetricSpec::Kind;

// v(t) = 12 - 1.5 t m/s from t = 0 to 8 s, then 0 (a stop at 1.5 m/s^2), sampled at 1 ms.
solvers::Series Stop() {
  solvers::Series s;
  s.names = {"v", "F"};
  s.columns.assign(2, {});
  for (int i = 0; i <= 10000; ++i) {
    const double t = 1e-3 * i;
    s.t.push_back(t);
    s.columns[0].push_back(std::max(0.0, 12.0 - 1.5 * t));
    s.columns[1].push_back(t < 1.0 ? 0.0 : 1e3 * (t - 1.0));
  }
  return s;
}

MetricSpec Spec(const std::string& name, Kind kind, const std::string& of, const std::string& unit = "1") {
  MetricSpec m;
  m.name = name;
  m.path = "metrics." + name;
  m.kind = kind;
  m.of = of;
  m.unit = unit;
  return m;
}

std::map<std::string, core::Quantity> Params() {
  return {{"t_estop", core::ParseQuantity("0 s")}, {"a_min", core::ParseQuantity("1.0 m/s^2")},
          {"a_max", core::ParseQuantity("1.4 m/s^2")}};
}

TEST(Metrics, EveryKindOnAKnownStop) {
  std::vector<MetricSpec> m;
  m.push_back(Spec("t_stop", Kind::kCrossing, "v", "s"));
  m.back().level = "0.01 m/s";
  m.back().direction = -1;
  m.back().from = "t_estop";
  m.push_back(Spec("a_mean", Kind::kMean, "v", "m/s^2"));
  m.back().derivative = 1;
  m.back().scale = -1.0;
  m.back().to = "t_stop - 0.1";
  m.back().min = "a_min";
  m.back().max = "a_max";
  m.push_back(Spec("distance", Kind::kIntegral, "v", "m"));
  m.push_back(Spec("v_at_2", Kind::kAt, "v", "m/s"));
  m.back().at = "2 s";
  m.push_back(Spec("v_max", Kind::kMax, "v", "m/s"));
  m.push_back(Spec("dv", Kind::kChange, "v", "m/s"));
  m.back().from = "1 s";
  m.back().to = "3 s";
  m.push_back(Spec("jerk_peak", Kind::kPeak, "v", "m/s^3"));
  m.back().derivative = 2;
  m.back().from = "1 s";
  m.back().to = "7 s";
  m.push_back(Spec("t_touch", Kind::kCrossing, "F", "ms"));
  m.back().level = "1 N";
  m.back().direction = 1;
  m.push_back(Spec("ratio", Kind::kExpression, "", "1"));
  m.back().value = "distance / (v_max^2 / (2 * a_mean))";
  m.push_back(Spec("F_final", Kind::kFinal, "F", "kN"));
  m.push_back(Spec("decel_peak", Kind::kMax, "v", "m/s^2"));  // the max of -dv/dt, not -(max of dv/dt)
  m.back().derivative = 1;
  m.back().scale = -1.0;
  const std::vector<MetricResult> r = solvers::EvaluateMetrics(m, Stop(), Params());
  EXPECT_NEAR(r[0].value, (12.0 - 0.01) / 1.5, 1e-6);  // the crossing between samples, interpolated
  EXPECT_NEAR(r[1].value, 1.5, 1e-9);
  EXPECT_EQ(r[1].status, MetricResult::Status::kFail);  // 1.5 > a_max = 1.4
  EXPECT_EQ(r[1].note, "above the maximum");
  EXPECT_NEAR(r[2].value, 12.0 * 12.0 / (2 * 1.5), 1e-4);  // v^2 / 2a: 48 m
  EXPECT_NEAR(r[3].value, 9.0, 1e-12);
  EXPECT_NEAR(r[4].value, 12.0, 1e-12);
  EXPECT_NEAR(r[5].value, -3.0, 1e-9);
  EXPECT_LT(r[6].value, 1e-6);  // a straight line has no jerk away from its kink
  EXPECT_NEAR(r[7].value, 1.001, 1e-9);
  EXPECT_NEAR(r[7].display, 1001.0, 1e-6);  // in ms
  EXPECT_NEAR(r[8].value, 1.0, 1e-4);
  EXPECT_NEAR(r[9].display, 9.0, 1e-12);
  EXPECT_NEAR(r[10].value, 1.5, 1e-9);
  EXPECT_FALSE(solvers::AllLimitsMet(r));
}

TEST(Metrics, ALevelNeverCrossedIsUndefinedAndFailsItsLimit) {
  std::vector<MetricSpec> m{Spec("t_slow", Kind::kCrossing, "v", "s")};
  m[0].level = "20 m/s";
  m[0].max = "1 s";
  const std::vector<MetricResult> r = solvers::EvaluateMetrics(m, Stop(), Params());
  EXPECT_TRUE(std::isnan(r[0].value));
  EXPECT_EQ(r[0].status, MetricResult::Status::kUndefined);
  EXPECT_NE(r[0].note.find("does not cross"), std::string::npos);
  EXPECT_FALSE(solvers::AllLimitsMet(r));
}

TEST(Metrics, CheckedBeforeTheRunWithTheirPath) {
  const auto expect = [](MetricSpec m, const std::string& message) {
    try {
      solvers::CheckMetrics({m}, {"v", "F"}, Params(), 0.0, 10.0);
      ADD_FAILURE() << "accepted; expected " << message;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect(Spec("a", Kind::kMax, "p_brake"), "metrics.a.of: no output named \"p_brake\" (outputs: v, F)");
  MetricSpec bad_from = Spec("b", Kind::kMax, "v");
  bad_from.from = "t_estopp";
  expect(bad_from, "metrics.b.from:");
  MetricSpec bad_dim = Spec("c", Kind::kMean, "v", "m/s^2");
  bad_dim.max = "2.5 bar";
  expect(bad_dim, "metrics.c.max: expected");
  MetricSpec crossing_unit = Spec("d", Kind::kCrossing, "v", "bar");
  crossing_unit.level = "1";
  expect(crossing_unit, "metrics.d.unit: a crossing is a time");
  expect(Spec("e", Kind::kExpression, ""), "metrics.e: missing \"value\"");
  MetricSpec unit = Spec("f", Kind::kMax, "v", "furlong");
  expect(unit, "metrics.f.unit:");
}

constexpr const char* kCharge = R"({
  "name": "charge",
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "parameters": {"P": "100 bar", "tau_max": "60 ms"},
  "components": {
    "src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
    "r":   {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
  },
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
  "simulation": {"t_end": 0.5, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
  "outputs": [{"name": "p", "var": "vol.a.p"}],
  "metrics": {
    "tau": {"kind": "crossing", "of": "p", "level": "(1 - 1/2.718281828459045) * P", "direction": "rising",
            "unit": "ms", "max": "tau_max", "doc": "time constant R V / beta"},
    "p_end": {"kind": "final", "of": "p", "unit": "bar"}
  },
  "report": {"title": "charging", "plots": [{"title": "pressure", "y": ["p:bar"], "to": "4 * tau_max"}]}
})";

TEST(Report, CommandWritesTheFiguresAndChecksTheLimits) {
  testing::TempDir dir;
  dir.Write("charge.json", kCharge);
  auto r = testing::RunCli("report charge.json -o run.csv --check --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("tau"), std::string::npos) << r.out;
  std::ifstream json(dir.path() + "/run.report.json");
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"passed\": true"), std::string::npos) << text.str();
  // tau = V / (G beta) = 55.6 ms, in the JSON in SI.
  EXPECT_NE(text.str().find("\"value\": 0.0555"), std::string::npos) << text.str();
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/run.report.md"));
  // A tighter limit fails: exit code 4 with --check, 0 without.
  r = testing::RunCli("report charge.json -o tight.csv --check --quiet --set tau_max=50ms", dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("LIMITS FAILED"), std::string::npos) << r.out;
  // The same figures from the earlier result, without simulating.
  r = testing::RunCli("report charge.json --from run.csv --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("55.56 ms"), std::string::npos) << r.out;
}

// gnuplot reads no HDF5 or MAT: the plot script carries the series, and the figure is the
// CSV run's, pixel for pixel (docs/results.md).
TEST(Report, PlotsAnHdf5OrMatResultAsTheCsv) {
  testing::TempDir dir;
  dir.Write("charge.json", kCharge);
  const auto bytes = [&](const std::string& name) {
    std::ifstream in(dir.path() + "/" + name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  for (const std::string stem : {"a", "b", "c"}) {
    const std::string ext = stem == "a" ? ".csv" : stem == "b" ? ".h5" : ".mat";
    const auto r = testing::RunCli("report charge.json -o " + stem + ext + " --quiet", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(bytes(stem + ".report.md").find("- result: `" + stem + ext + "`"), std::string::npos);
  }
  EXPECT_EQ(bytes("a.gp").find("$result << EOD"), std::string::npos);
  EXPECT_NE(bytes("b.gp").find("$result << EOD\ntime [s],p [Pa]\n0,0\n0.001,178389.67"), std::string::npos) << bytes("b.gp");
  ASSERT_GT(bytes("a.png").size(), 1000u);
  EXPECT_EQ(bytes("b.png"), bytes("a.png"));
  EXPECT_EQ(bytes("c.png"), bytes("a.png"));
}

TEST(Report, BadMetricIsBadInputBeforeTheRun) {
  testing::TempDir dir;
  std::string text = kCharge;
  text.replace(text.find("\"of\": \"p\""), 9, "\"of\": \"q\"");
  dir.Write("bad.json", text);
  const auto r = testing::RunCli("report bad.json -o out.csv", dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("metrics.tau.of: no output named \"q\""), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv"));
  dir.Write("kind.json", std::string(kCharge).replace(std::string(kCharge).find("\"crossing\""), 10, "\"cross\""));
  const auto k = testing::RunCli("report kind.json -o out.csv", dir.path());
  EXPECT_EQ(k.exit_code, 2) << k.out;
  EXPECT_NE(k.out.find("metrics.tau.kind: unknown kind \"cross\""), std::string::npos) << k.out;
}

}  // namespace
}  // namespace hydromech
