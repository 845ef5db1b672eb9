// hydromech fit SPEC.json [-o DIR] [-j N] [--compare-sensitivities] [-q] [SIMULATION FLAGS]
// (docs/fitting.md): the netlist's parameters estimated from measured experiments, with
// standard errors, correlations and the fitted netlist.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/fit_spec.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"
#include "solvers/fit/estimator.hpp"
#include "solvers/fit/fit_report.hpp"
#include "solvers/fit/sensitivity_check.hpp"

namespace hydromech::cli {

namespace {

struct FitArguments {
  std::string out;
  int jobs = 1;
  bool quiet = false, compare = false;
  SimulationFlags settings;
};

const CommandSpec<FitArguments>& FitSpec() {
  using A = FitArguments;
  static const CommandSpec<A> spec{
      "fit", "SPEC.json [options]",
      "estimate netlist parameters from measured experiments (Ceres, IDAS sensitivities) -> OUT/fit.json, fit.md, "
      "fitted.json (an extends of the netlist with the estimates), one CSV and PNG per experiment (docs/fitting.md)",
      {{{"-o", "--out"}, "DIR", "the results' folder (default SPEC's name _fit)", [](A& a, const std::string& v) { a.out = v; }},
       {{"-j", "--jobs"}, "N", "experiments simulated in parallel (default 1)",
        [](A& a, const std::string& v) { a.jobs = ParseJobs(v); }},
       {{"--compare-sensitivities"}, "",
        "no fit: the sensitivities at the start values by IDAS and by central differences, side by side",
        [](A& a, const std::string&) { a.compare = true; }},
       {{"-q", "--quiet"}, "", "no iteration lines", [](A& a, const std::string&) { a.quiet = true; }}},
      true, ""};
  return spec;
}

void PrintEstimates(const solvers::fit::FitResult& r) {
  std::fprintf(stderr, "%s after %d iterations (%ld evaluations, %ld Jacobians, %ld failed trial steps), %.2f s, s^2 = %.4g\n",
               r.converged ? "converged" : "NOT converged", r.iterations, r.evaluations, r.jacobians, r.failed_evaluations,
               r.wall_seconds, r.s2);
  for (const solvers::fit::ParameterEstimate& p : r.parameters) {
    std::fprintf(stderr, "  %-14s = %-14.8g +- %-10.3g %s\n", p.name.c_str(), p.estimate / p.scale, p.se / p.scale,
                 p.unit.c_str());
  }
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace

int Fit(const std::vector<std::string>& args) {
  FitArguments a;
  std::vector<std::string> positionals;
  const CommandSpec<FitArguments>& cmd = FitSpec();
  if (!ParseCommand(cmd, args, a, positionals, &a.settings)) {
    std::fputs(CommandHelp(cmd).c_str(), stdout);
    return 0;
  }
  if (positionals.size() != 1) throw core::InputError("fit: expected one SPEC.json (hydromech fit --help)");
  netlists::FitSpec spec = netlists::LoadFitSpec(positionals[0]);
  WithFlags(solvers::SimulationOptions{}, a.settings);  // a bad flag is bad input before any run
  const SimulationFlags flags = a.settings;
  const solvers::fit::SettingsFn settings = [flags](const solvers::SimulationOptions& o) { return WithFlags(o, flags); };
  for (netlists::FitExperiment& e : spec.experiments) solvers::fit::ReadExperimentData(e);
  std::vector<solvers::fit::ExperimentModel> models;
  for (size_t e = 0; e < spec.experiments.size(); ++e) models.emplace_back(spec, static_cast<int>(e), DefaultRegistry(), settings);
  if (a.compare) {
    std::fputs(solvers::fit::CompareSensitivities(spec, models).c_str(), stdout);
    return 0;
  }
  solvers::fit::FitOptions options;
  options.settings = settings;
  options.jobs = a.jobs;
  if (!a.quiet) options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const solvers::fit::FitResult result = solvers::fit::RunFit(spec, models, options);
  PrintEstimates(result);
  const std::string dir = a.out.empty() ? std::filesystem::path(spec.path).stem().string() + "_fit" : a.out;
  std::vector<std::string> notes;
  for (const std::string& f : solvers::fit::WriteFitReport(spec, models, result, dir, notes)) {
    std::fprintf(stderr, "wrote %s\n", f.c_str());
  }
  for (const std::string& n : notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  return 0;
}

}  // namespace hydromech::cli
