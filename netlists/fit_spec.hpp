#pragma once
// The fit spec (docs/fitting.md): the netlist, the parameters to estimate (start value and
// bounds in units), the experiments (each: its --set overrides and a measured CSV whose columns
// map to the netlist's outputs with their noise level), the solver settings and how the
// parameter sensitivities are computed. LoadFitSpec reads and checks it; a mistake is
// core::InputError naming the spec's JSON path.
#include <string>
#include <vector>

#include "netlists/loader.hpp"
#include "solvers/metrics.hpp"

namespace hydromech::netlists {

/// A parameter to estimate: any --set name (a netlist parameter "R", a component's "valve.x0").
struct FitParameter {
  std::string name;
  std::string path;  // "parameters.R": where errors point
  double start = 0.0, lower = -1e300, upper = 1e300;  // SI
  std::string unit;   // the unit the spec writes it in ("%", "L"; "" a bare number)
  double scale = 1.0; // SI value of one display unit
  double truth = 0.0; // "truth": the value synthetic data were made with (NaN: not given)
};

/// One measured CSV column and the netlist output it is compared with.
struct FitColumn {
  std::string column;  // CSV header name (without its "[unit]")
  std::string output;  // the netlist's output name, or an --output probe ("V0.a.p")
  double sigma = 0.0;  // SI: the measurement's noise level (residual = (model - data) / sigma)
  std::string path;
};

struct FitExperiment {
  std::string name;
  std::string path;              // "experiments[0]"
  std::vector<Override> overrides;  // its "set" (inputs: "u.points")
  std::string data;              // the CSV's absolute path ("" when given in memory)
  solvers::Series measured;      // the data: solvers::fit::ReadExperimentData (or a study's)
  std::vector<FitColumn> columns;
  double from = -1e300, to = 1e300;  // the time window used (s)
};

/// kAuto: forward where it agrees with central differences at the start values (within
/// kAutoAgreement), else central differences, per experiment (solvers/fit/sensitivity_check).
enum class SensitivityMethod { kAuto, kForward, kCentralDifferences };

struct FitSpec {
  std::string path, dir, text;
  std::string name;
  std::string netlist;              // absolute path
  std::vector<Override> overrides;  // "set": every experiment
  std::string simulation;           // "simulation" JSON object text over the netlist's ("" none)
  std::vector<FitParameter> parameters;
  std::vector<FitExperiment> experiments;
  SensitivityMethod sensitivities = SensitivityMethod::kAuto;
  int max_iterations = 50;
  double correlation_limit = 0.95;  // |correlation| above it: the pair is reported as not separable
  /// "standard_errors": "sigma" (default): the columns' sigma are the noise levels, cov = (J^T J)^-1
  /// of the weighted residuals; "residuals": sigma are relative weights, cov = s^2 (J^T J)^-1 with
  /// the residual variance s^2 = sum r^2 / (m - n).
  bool errors_from_residuals = false;
};

/// Reads and checks the spec (not the data: solvers::fit reads the CSVs); paths in it are
/// relative to its folder.
FitSpec LoadFitSpec(const std::string& path);
FitSpec ParseFitSpec(const std::string& text, const std::string& path);

/// The netlist text of an experiment: an "extends" of the spec's netlist with its simulation
/// block; load it with base folder spec.dir.
std::string ExperimentNetlistText(const FitSpec& spec);
/// The --set overrides of an experiment at the parameter values theta (SI): the spec's, the
/// experiment's, then the parameters'.
std::vector<Override> ExperimentOverrides(const FitSpec& spec, const FitExperiment& e, const std::vector<double>& theta);

}  // namespace hydromech::netlists
