// hydromech fit in process (issue 15, docs/fitting.md): the spec's checks; the covariance
// analysis against the closed form of a straight-line fit; an unidentifiable pair (two
// parameters that only enter as a ratio) flagged; a study over seeds of a charged volume
// (synthetic data at known values, Gaussian noise) recovered within 2 standard errors and
// its standard errors against the spread over the seeds; the report's files and the fitted
// netlist that reproduces the fit. Forward sensitivities against central differences on the
// reduced brake system: sensitivity_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/fit_spec.hpp"
#include "solvers/fit/estimator.hpp"
#include "solvers/fit/fit_report.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

namespace fs = std::filesystem;
using netlists::ParseFitSpec;

const std::string kSource = HYDROMECH_SOURCE_DIR;

std::string SpecError(const std::string& text) {
  try {
    ParseFitSpec(text, kSource + "/examples/fitting/spec.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kGood = R"({"netlist": "../charge_volume.json",
  "parameters": {"G": {"start": 2e-11, "lower": 1e-12, "upper": 1e-10}},
  "experiments": [{"data": "d.csv", "columns": {"p": {"sigma": "0.5 bar"}}}]})";

TEST(FitSpec, MistakesNameTheirJsonPath) {
  EXPECT_EQ(SpecError(kGood), "(no error)");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"netlist": "a.json", "parameters": {}, "experiments": []})", "parameters: none to estimate"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1, "lower": 2}}, "experiments": [{}]})",
       "parameters.G.start: outside [lower, upper]"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": "1 bar", "upper": "3 mm"}}, "experiments": [{}]})",
       "parameters.G.upper: length [m], but the start value is pressure [Pa]"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1, "stat": 2}}, "experiments": [{}]})",
       "parameters.G.stat: unknown key"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1}}, "experiments": [{"data": "d.csv"}]})",
       "experiments[0]: missing \"columns\""},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1}},
           "experiments": [{"data": "d.csv", "columns": {"p": {"sigma": 0}}}]})",
       "experiments[0].columns.p.sigma: must be positive"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1}},
           "experiments": [{"data": 3, "columns": {"p": {"sigma": 1}}}]})",
       "experiments[0].data: expected a CSV file name, got 3"},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1}}, "sensitivities": "adjoint",
           "experiments": [{"data": "d.csv", "columns": {"p": {"sigma": 1}}}]})",
       "sensitivities: expected \"auto\", \"forward\""},
      {R"({"netlist": "a.json", "parameters": {"G": {"start": 1}}, "max_iterations": 2.5,
           "experiments": [{"data": "d.csv", "columns": {"p": {"sigma": 1}}}]})",
       "max_iterations: expected a whole number"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_NE(SpecError(text).find(expected), std::string::npos) << SpecError(text) << "\n  expected: " << expected;
  }
}

TEST(FitCovariance, StraightLineAgreesWithTheClosedForm) {
  // y = a + b t at t = 0..9, sigma 1: cov = (X^T X)^-1 exactly.
  Eigen::MatrixXd J(10, 2);
  for (int k = 0; k < 10; ++k) J(k, 0) = 1.0, J(k, 1) = k;
  const solvers::fit::Covariance c = solvers::fit::AnalyseCovariance(J, 1.0, {"a", "b"}, 0.95);
  const Eigen::Matrix2d expected = (J.transpose() * J).inverse();
  EXPECT_NEAR(c.covariance(0, 0), expected(0, 0), 1e-12);
  EXPECT_NEAR(c.covariance(0, 1), expected(0, 1), 1e-12);
  EXPECT_NEAR(c.se[1], std::sqrt(expected(1, 1)), 1e-12);
  EXPECT_NEAR(c.correlation(0, 1), expected(0, 1) / std::sqrt(expected(0, 0) * expected(1, 1)), 1e-12);
  EXPECT_TRUE(c.warnings.empty());
  // A column that is a multiple of another: undetermined, and named.
  J.col(1) = 3.0 * J.col(0);
  const solvers::fit::Covariance s = solvers::fit::AnalyseCovariance(J, 1.0, {"a", "b"}, 0.95);
  EXPECT_TRUE(std::isinf(s.se[0]) && std::isinf(s.se[1]));
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("near-singular"), std::string::npos) << s.warnings[0];
}

/// Synthetic data of examples/charge_volume.json at the given overrides: p [bar] every 5 ms
/// with Gaussian noise of sigma_bar.
void WriteChargeData(const std::string& path, const std::vector<netlists::Override>& truth, double sigma_bar,
                     unsigned seed) {
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(kSource + "/examples/charge_volume.json", truth, DefaultRegistry());
  const testing::Trajectory tr = testing::Simulate(net, net.simulation);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_bar);
  std::ofstream f(path);
  f << "time [s],p [bar]\n";
  f.precision(12);
  for (size_t k = 0; k < tr.t.size(); ++k) f << tr.t[k] << "," << tr[0][k] / 1e5 + noise(rng) << "\n";
}

std::string ChargeSpec(const std::string& dir, const std::string& params, const std::string& method = "forward") {
  const std::string text = R"({"name": "charge", "netlist": ")" + kSource + R"(/examples/charge_volume.json",
    "parameters": )" + params + R"(, "sensitivities": ")" + method + R"(",
    "experiments": [{"name": "charge", "data": "d.csv", "columns": {"p": {"sigma": "0.5 bar"}}}]})";
  std::ofstream(dir + "/spec.json") << text;
  return dir + "/spec.json";
}

struct Fitted {
  netlists::FitSpec spec;
  std::vector<solvers::fit::ExperimentModel> models;
  solvers::fit::FitResult result;
};

void FitFile(const std::string& path, Fitted& f) {
  f.spec = netlists::LoadFitSpec(path);
  for (netlists::FitExperiment& e : f.spec.experiments) solvers::fit::ReadExperimentData(e);
  for (size_t e = 0; e < f.spec.experiments.size(); ++e) f.models.emplace_back(f.spec, static_cast<int>(e), DefaultRegistry(), nullptr);
  f.result = solvers::fit::RunFit(f.spec, f.models, {});
}

const char* kPG = R"({"P": {"start": "80 bar", "lower": "1 bar", "upper": "500 bar", "truth": "100 bar"},
                      "G": {"start": 1.5e-11, "lower": 1e-13, "upper": 1e-9, "truth": 1e-11}})";

TEST(FitStudy, SeedsAreRecoveredWithinTwoStandardErrorsAndTheErrorsMatchTheSpread) {
  // 400 seeds x 2 parameters (7 s), each fit from 20-50 % off. The coverage of +-2 SE is 95.4 %
  // for a linear model; over the first 60 seeds it is 94.2 % (sampling noise +-2.7 %), over
  // 400 95.6 %, over 1000 95.1 % (FIT_SEEDS=1000 prints each z; docs/fitting.md).
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  const std::string spec = ChargeSpec(dir, kPG);
  const int seeds = std::getenv("FIT_SEEDS") ? std::atoi(std::getenv("FIT_SEEDS")) : 400;
  int inside = 0;
  std::vector<std::vector<double>> estimates(2);
  std::vector<double> se_sum(2, 0.0);
  for (int seed = 1; seed <= seeds; ++seed) {
    WriteChargeData(dir + "/d.csv", {}, 0.5, static_cast<unsigned>(seed));
    Fitted f;
    FitFile(spec, f);
    ASSERT_TRUE(f.result.converged) << f.result.termination;
    for (int j = 0; j < 2; ++j) {
      const solvers::fit::ParameterEstimate& p = f.result.parameters[j];
      inside += std::abs(p.estimate - p.truth) <= 2.0 * p.se;
      if (std::getenv("FIT_SEEDS")) std::printf("seed %d %d z %.3f\n", seed, j, (p.estimate - p.truth) / p.se);
      estimates[j].push_back(p.estimate);
      se_sum[j] += p.se;
    }
  }
  EXPECT_GE(inside, 0.95 * 2 * seeds) << inside << " of " << 2 * seeds << " within 2 SE";
  for (int j = 0; j < 2; ++j) {
    double mean = 0.0, var = 0.0;
    for (double e : estimates[j]) mean += e / seeds;
    for (double e : estimates[j]) var += (e - mean) * (e - mean) / (seeds - 1);
    const double spread = std::sqrt(var), se = se_sum[j] / seeds;
    EXPECT_NEAR(se / spread, 1.0, 0.3) << "parameter " << j << ": mean SE " << se << ", spread " << spread;
  }
}

TEST(FitStudy, AProductPairIsFlaggedAsNotSeparable) {
  // tau = V / (G beta): V and G only enter as a ratio.
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 7);
  Fitted f;
  FitFile(ChargeSpec(dir, R"({"V": {"start": "1.3 L", "lower": "0.1 L", "upper": "10 L"},
                               "G": {"start": 1.2e-11, "lower": 1e-13, "upper": 1e-9}})"),
          f);
  bool pair = false, singular = false;
  for (const std::string& w : f.result.warnings) {
    pair |= w.find("V and G cannot be separated") != std::string::npos;
    singular |= w.find("near-singular") != std::string::npos;
  }
  EXPECT_TRUE(pair && singular) << ::testing::PrintToString(f.result.warnings);
  // The ratio they enter through is still fitted: tau = 55.6 ms.
  EXPECT_NEAR(f.result.theta[0] / f.result.theta[1], 1e-3 / 1e-11, 0.02 * 1e-3 / 1e-11);
}

TEST(FitReport, FilesAndAFittedNetlistThatReproducesTheFit) {
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 3);
  Fitted f;
  FitFile(ChargeSpec(dir, kPG, "central-differences"), f);
  std::vector<std::string> notes;
  const std::vector<std::string> files = solvers::fit::WriteFitReport(f.spec, f.models, f.result, dir + "/out", notes);
  for (const char* name : {"fit.json", "fit.md", "fitted.json", "charge.csv"}) {
    EXPECT_TRUE(fs::exists(dir + "/out/" + name)) << name;
  }
  // The fitted netlist, loaded as `hydromech run` would, carries the estimates.
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(dir + "/out/fitted.json", {}, DefaultRegistry());
  EXPECT_NEAR(net.parameters.at("P").si, f.result.theta[0], 1e-9 * f.result.theta[0]);
  EXPECT_NEAR(net.parameters.at("G").si, f.result.theta[1], 1e-9 * f.result.theta[1]);
  std::ifstream json(dir + "/out/fit.json");
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"standard_error\""), std::string::npos);
  EXPECT_NE(text.str().find("\"rms_over_sigma\""), std::string::npos);
}

TEST(FitRobustness, AFailedTrialStepIsRejectedAndTheFitGoesOn) {
  // G unbounded below, from 10x its value: Levenberg-Marquardt's first steps propose G < 0,
  // which hydraulic.LaminarRestriction refuses; those trial points fail and are rejected.
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 5);
  Fitted f;
  FitFile(ChargeSpec(dir, R"({"G": {"start": 1e-10}, "P": {"start": "150 bar"}})"), f);
  EXPECT_GT(f.result.failed_evaluations, 0);
  EXPECT_TRUE(f.result.converged) << f.result.termination;
  EXPECT_NEAR(f.result.theta[0], 1e-11, 3.0 * f.result.parameters[0].se);
  EXPECT_NEAR(f.result.theta[1], 1e7, 3.0 * f.result.parameters[1].se);
}

TEST(FitCost, AJacobianOnlyAtAcceptedPointsAndNeverTwiceAtOne) {
  // Bounded parameters: Ceres's projected line search would evaluate a Jacobian (a forward run)
  // at every trial point, the rejected ones too; the estimate's covariance takes the Jacobian
  // of its accepted step.
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 11);
  Fitted f, a;
  FitFile(ChargeSpec(dir, R"({"P": {"start": "60 bar", "lower": "1 bar", "upper": "500 bar"},
                               "G": {"start": 3e-11, "lower": 1e-13, "upper": 1e-9}})"), f);
  ASSERT_TRUE(f.result.converged) << f.result.termination;
  EXPECT_GT(f.result.evaluations, f.result.accepted);  // trial points evaluated as well
  EXPECT_EQ(f.result.jacobians, f.result.accepted + f.result.polished);  // the start's, each accepted step's, the polish's
  FitFile(ChargeSpec(dir, kPG, "auto"), a);
  EXPECT_EQ(a.result.jacobians, a.result.accepted - 1 + a.result.polished);  // the start's is the auto check's
}

TEST(FitCost, EveryResidualIsAPlainRunsAtJacobianPointsToo) {
  // The reduced brake system's first 1.5 s of small steps: its forward runs take other steps
  // than its plain runs, so their values differ at the tolerance. The reported cost must be the
  // plain run's at the estimate, to the last bits.
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  std::ifstream in(kSource + "/examples/fitting/data/small_steps.csv");
  std::ofstream out(dir + "/d.csv");
  std::string line;
  for (int k = 0; k <= 151 && std::getline(in, line); ++k) out << line << "\n";
  out.close();
  const std::string text = R"({"name": "steps", "netlist": ")" + kSource + R"(/netlists/reduced_brake_system.json",
    "parameters": {"R": {"start": "0.4 %", "lower": "0 %", "upper": "5 %"}, "u0": {"start": -0.018}},
    "sensitivities": "forward", "max_iterations": 2,
    "experiments": [{"name": "steps", "set": {"u.points": [[0, 0], [1, 0.025], [3, -0.03]]}, "data": "d.csv",
                     "columns": {"p_brake": {"sigma": "0.1 bar"}, "x_piston": {"sigma": "0.01 mm"}}}]})";
  std::ofstream(dir + "/spec.json") << text;
  Fitted f;
  FitFile(dir + "/spec.json", f);
  const solvers::fit::ExperimentModel& m = f.models[0];
  const std::vector<double> v = m.Predict(f.result.theta).value;
  double cost = 0.0;
  for (size_t k = 0; k < v.size(); ++k) cost += 0.5 * std::pow((v[k] - m.points().value[k]) / m.points().sigma[k], 2);
  EXPECT_NEAR(f.result.cost, cost, 1e-12 * cost);
}

TEST(FitPolish, AFitCutShortNearItsOptimumEndsOnIt) {
  // Near the optimum the trust region's acceptance test reads the simulations' tolerance noise;
  // the final Gauss-Newton step (estimator.cpp Polish) does not. Here the trust region takes no
  // step at all (max_iterations 0) from 1-1.5 SE beside the optimum.
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 13);
  Fitted full;
  FitFile(ChargeSpec(dir, kPG), full);
  ASSERT_TRUE(full.result.converged) << full.result.termination;
  EXPECT_LT(full.result.optimum_offset, 0.05);
  const double P = full.result.theta[0], G = full.result.theta[1];
  const double sP = full.result.parameters[0].se, sG = full.result.parameters[1].se;
  char params[256];
  std::snprintf(params, sizeof params, R"({"P": {"start": %.17g, "lower": 1e5}, "G": {"start": %.17g, "lower": 1e-13}})",
                P + 1.5 * sP, G - 1.0 * sG);
  const std::string text = R"({"name": "charge", "netlist": ")" + kSource + R"(/examples/charge_volume.json",
    "parameters": )" + std::string(params) + R"(, "sensitivities": "forward", "max_iterations": 0,
    "experiments": [{"name": "charge", "data": "d.csv", "columns": {"p": {"sigma": "0.5 bar"}}}]})";
  std::ofstream(dir + "/short.json") << text;
  Fitted cut;
  FitFile(dir + "/short.json", cut);
  EXPECT_TRUE(cut.result.polished);
  EXPECT_NEAR(cut.result.theta[0], P, 0.05 * sP);
  EXPECT_NEAR(cut.result.theta[1], G, 0.05 * sG);
  EXPECT_LT(cut.result.optimum_offset, 0.05);
}

TEST(FitSensitivities, AutoKeepsForwardWhereItAgreesAndBothMethodsFitAlike) {
  const testing::TempDir scratch;
  const std::string dir = scratch.path();
  WriteChargeData(dir + "/d.csv", {}, 0.5, 9);
  Fitted a, c;
  FitFile(ChargeSpec(dir, kPG, "auto"), a);
  EXPECT_EQ(a.result.sensitivities, "charge: forward");
  FitFile(ChargeSpec(dir, kPG, "central-differences"), c);
  EXPECT_EQ(c.result.sensitivities, "charge: central differences");
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(a.result.theta[j], c.result.theta[j], 0.05 * a.result.parameters[j].se) << j;
    EXPECT_NEAR(a.result.parameters[j].se, c.result.parameters[j].se, 1e-3 * a.result.parameters[j].se) << j;
  }
}

TEST(FitExamples, SpecsDataAndStartValuesLoad) {
  for (const char* name : {"reduced_brake_identification.json", "reduced_brake_small_steps.json",
                           "static_characteristic_fit.json"}) {
    netlists::FitSpec spec = netlists::LoadFitSpec(kSource + "/examples/fitting/" + name);
    for (netlists::FitExperiment& e : spec.experiments) solvers::fit::ReadExperimentData(e);
    for (size_t e = 0; e < spec.experiments.size(); ++e) {
      const solvers::fit::ExperimentModel m(spec, static_cast<int>(e), DefaultRegistry(), nullptr);
      EXPECT_GT(m.points().t.size(), 500u) << name;
    }
    for (const netlists::FitParameter& p : spec.parameters) EXPECT_TRUE(std::isfinite(p.truth)) << name << " " << p.name;
  }
}

TEST(FitCli, FitsWritesAndRefusesBadInputWithExitTwo) {
  const testing::TempDir dir;
  WriteChargeData(dir.path() + "/d.csv", {}, 0.5, 11);
  const std::string spec = ChargeSpec(dir.path(), kPG);
  const testing::CliResult ok = testing::RunCli("fit spec.json -o out -q", dir.path());
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("converged"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("wrote out/fitted.json"), std::string::npos) << ok.out;
  const testing::CliResult run = testing::RunCli("run out/fitted.json -o fitted.csv -q", dir.path());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  // A column the CSV lacks, a type error: bad input naming the JSON path, exit 2, earlier results kept.
  const std::string before = dir.Read("out/fit.json");
  dir.Write("bad.json", std::string(R"({"netlist": ")") + kSource + R"(/examples/charge_volume.json",
    "parameters": {"G": {"start": 2e-11}},
    "experiments": [{"data": "d.csv", "columns": {"p_brake": {"sigma": "0.5 bar"}}}]})");
  const testing::CliResult bad = testing::RunCli("fit bad.json -o out -q", dir.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("experiments[0].columns.p_brake"), std::string::npos) << bad.out;
  dir.Write("bad2.json", R"({"netlist": "x.json", "parameters": {"G": {"start": [1]}}, "experiments": []})");
  const testing::CliResult bad2 = testing::RunCli("fit bad2.json -o out -q", dir.path());
  EXPECT_EQ(bad2.exit_code, 2) << bad2.out;
  EXPECT_NE(bad2.out.find("parameters.G.start"), std::string::npos) << bad2.out;
  EXPECT_EQ(dir.Read("out/fit.json"), before);
}

}  // namespace
}  // namespace hydromech
