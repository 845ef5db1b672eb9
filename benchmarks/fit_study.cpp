// The fit's study over seeds (docs/fitting.md, issue 15): the experiments of a fit spec
// simulated at the parameters' "truth", Gaussian noise of each column's sigma added at the
// measurement points of the spec's data files, fitted from the spec's start values, once per
// seed. Prints per parameter the share of seeds within 2 standard errors of the truth and the
// mean standard error against the spread of the estimates, and the time per fit.
//   build/bin/fit_study examples/fitting/reduced_brake_identification.json --seeds 20
//       [--params R,x0,PA_x0,u0] [--sensitivities auto|forward|central-differences] [--rtol X] [--csv OUT.csv]
//       [--jobs N] [--sigma-scale F] [--noise-scale F] [--verbose]
// --params keeps those parameters (the others stay at the netlist's values, which are the truth
// in the examples); --seeds 1 is the timing benchmark of one fit; --jobs runs N seeds at once
// (each fit on one core; the per-fit times are then those of a shared machine). The data are
// simulated at rtol = atol = 1e-10 (the plant's exact response) before the noise is added; --sigma-scale
// multiplies every column's sigma (the noise drawn and the weights): a bias that shrinks with it
// relative to the standard errors is the model's curvature (order sigma^2), not the method's;
// --noise-scale multiplies the noise drawn only (0: the clean data, whose optimum is the truth).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/fit_spec.hpp"
#include "netlists/result_columns.hpp"
#include "solvers/fit/estimator.hpp"

namespace {

using namespace hydromech;

constexpr double kExact = 1e-10;  // rtol and atol of the synthetic data's simulations

struct Arguments {
  std::string spec, params, csv, method;
  int seeds = 10;
  int jobs = 1;
  double sigma_scale = 1.0, noise_scale = 1.0;
  bool verbose = false;  // each fit's iterations
  double rtol = 0.0;  // > 0: rtol and atol of every experiment
};

Arguments Parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw core::InputError(k + ": missing value");
      return argv[++i];
    };
    if (k == "--seeds") a.seeds = std::stoi(value());
    else if (k == "--params") a.params = value();
    else if (k == "--csv") a.csv = value();
    else if (k == "--sensitivities") a.method = value();
    else if (k == "--rtol") a.rtol = std::stod(value());
    else if (k == "--jobs") a.jobs = std::max(1, std::stoi(value()));
    else if (k == "--sigma-scale") a.sigma_scale = std::stod(value());
    else if (k == "--noise-scale") a.noise_scale = std::stod(value());
    else if (k == "--verbose") a.verbose = true;
    else if (a.spec.empty()) a.spec = k;
    else throw core::InputError("unknown argument " + k);
  }
  if (a.spec.empty()) throw core::InputError("usage: fit_study SPEC.json [--seeds N] [--params a,b] [--csv OUT]");
  return a;
}

/// The spec with only the parameters named in `keep` (all when empty); each must have a truth.
void Select(netlists::FitSpec& spec, const Arguments& a) {
  if (!a.params.empty()) {
    std::vector<netlists::FitParameter> kept;
    for (const std::string& name : netlists::SplitList(a.params)) {
      bool found = false;
      for (const netlists::FitParameter& p : spec.parameters) {
        if (p.name == name) kept.push_back(p), found = true;
      }
      if (!found) throw core::InputError("--params: the spec has no parameter " + name);
    }
    spec.parameters = kept;
  }
  for (const netlists::FitParameter& p : spec.parameters) {
    if (!std::isfinite(p.truth)) throw core::InputError(p.path + ": a study needs its \"truth\"");
  }
  for (netlists::FitExperiment& e : spec.experiments) {
    for (netlists::FitColumn& c : e.columns) c.sigma *= a.sigma_scale;
  }
  if (a.method == "central-differences") spec.sensitivities = netlists::SensitivityMethod::kCentralDifferences;
  if (a.method == "forward") spec.sensitivities = netlists::SensitivityMethod::kForward;
}

/// One worker's experiments: each seed replaces their measured values. rtol > 0: rtol and atol
/// of every experiment.
std::vector<solvers::fit::ExperimentModel> Models(const netlists::FitSpec& spec, double rtol) {
  solvers::fit::SettingsFn settings;
  if (rtol > 0.0) {
    settings = [rtol](solvers::SimulationOptions o) {
      o.rtol = o.atol = rtol;
      return o;
    };
  }
  std::vector<solvers::fit::ExperimentModel> models;
  for (size_t e = 0; e < spec.experiments.size(); ++e) models.emplace_back(spec, static_cast<int>(e), DefaultRegistry(), settings);
  return models;
}

/// The fit of one seed's synthetic data: the clean predictions plus N(0, sigma) noise.
solvers::fit::FitResult FitSeed(const netlists::FitSpec& spec, std::vector<solvers::fit::ExperimentModel>& models,
                                const std::vector<std::vector<double>>& clean, int seed, const Arguments& a) {
  std::mt19937_64 rng(static_cast<unsigned>(seed));
  std::normal_distribution<double> unit(0.0, 1.0);
  for (size_t e = 0; e < models.size(); ++e) {
    std::vector<double> v = clean[e];
    for (size_t k = 0; k < v.size(); ++k) v[k] += a.noise_scale * models[e].points().sigma[k] * unit(rng);
    models[e].ReplaceValues(v);
  }
  solvers::fit::FitOptions options;
  if (a.verbose) options.log = [seed](const std::string& line) { std::printf("seed %3d %s\n", seed, line.c_str()); };
  return solvers::fit::RunFit(spec, models, options);
}

/// Every seed's fit, in seed order; `jobs` workers take the seeds in turn.
std::vector<solvers::fit::FitResult> FitSeeds(const netlists::FitSpec& spec, const Arguments& a,
                                              const std::vector<std::vector<double>>& clean) {
  std::vector<solvers::fit::FitResult> results(a.seeds);
  std::mutex mutex;
  int next = 1;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      std::vector<solvers::fit::ExperimentModel> models = Models(spec, a.rtol);
      for (;;) {
        int seed = 0;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (next > a.seeds || failure) return;
          seed = next++;
        }
        solvers::fit::FitResult r = FitSeed(spec, models, clean, seed, a);
        std::lock_guard<std::mutex> lock(mutex);
        std::printf("seed %3d: %.2f s, %d iterations, %s\n", seed, r.wall_seconds, r.iterations,
                    r.converged ? "converged" : "NOT converged");
        std::fflush(stdout);
        results[seed - 1] = std::move(r);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      failure = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int w = 0; w < std::min(a.jobs, a.seeds); ++w) workers.emplace_back(work);
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

int Study(const Arguments& a) {
  netlists::FitSpec spec = netlists::LoadFitSpec(a.spec);
  Select(spec, a);
  for (netlists::FitExperiment& e : spec.experiments) solvers::fit::ReadExperimentData(e);
  std::vector<double> truth;
  for (const netlists::FitParameter& p : spec.parameters) truth.push_back(p.truth);
  std::vector<std::vector<double>> clean;
  // The plant's exact response: a run far tighter than the fits', so that their own tolerance
  // error is a model error, as it is against real measurements.
  for (const solvers::fit::ExperimentModel& m : Models(spec, kExact)) clean.push_back(m.Predict(truth).value);
  const std::vector<solvers::fit::FitResult> results = FitSeeds(spec, a, clean);
  const size_t n = truth.size();
  std::vector<int> inside(n, 0);
  std::vector<std::vector<double>> est(n), se(n);
  std::FILE* csv = a.csv.empty() ? nullptr : std::fopen(a.csv.c_str(), "w");
  if (csv) std::fprintf(csv, "seed,parameter,estimate,se,truth,z,seconds,iterations\n");
  double seconds = 0.0;
  int converged = 0;
  for (int seed = 1; seed <= a.seeds; ++seed) {
    const solvers::fit::FitResult& r = results[seed - 1];
    seconds += r.wall_seconds;
    converged += r.converged;
    for (size_t j = 0; j < n; ++j) {
      const solvers::fit::ParameterEstimate& p = r.parameters[j];
      const double z = (p.estimate - p.truth) / p.se;
      inside[j] += std::abs(z) <= 2.0;
      est[j].push_back(p.estimate);
      se[j].push_back(p.se);
      if (csv) std::fprintf(csv, "%d,%s,%.17g,%.17g,%.17g,%.6f,%.3f,%d\n", seed, p.name.c_str(), p.estimate, p.se, p.truth, z, r.wall_seconds, r.iterations);
    }
  }
  if (csv) std::fclose(csv);
  std::printf("\n%zu parameters, %d seeds, %d converged, %.2f s per fit (sensitivities %s)\n", n, a.seeds, converged,
              seconds / a.seeds, results.back().sensitivities.c_str());
  std::printf("parameter  within 2 SE  mean SE  spread (sd of estimates)  SE / spread\n");
  int all = 0;
  for (size_t j = 0; j < n; ++j) {
    double mean = 0.0, var = 0.0, mse = 0.0;
    for (double x : est[j]) mean += x / a.seeds;
    for (double x : est[j]) var += (x - mean) * (x - mean) / std::max(1, a.seeds - 1);
    for (double x : se[j]) mse += x / a.seeds;
    all += inside[j];
    std::printf("%-10s %5.1f %%  %.4g  %.4g  %.3f\n", spec.parameters[j].name.c_str(), 100.0 * inside[j] / a.seeds, mse,
                std::sqrt(var), a.seeds > 1 ? mse / std::sqrt(var) : NAN);
  }
  std::printf("all        %5.1f %% within 2 SE\n", 100.0 * all / (a.seeds * static_cast<double>(n)));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Study(Parse(argc, argv));
  } catch (const hydromech::core::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
