#pragma once
// One experiment of a fit (docs/fitting.md): the netlist at parameter values theta simulated
// over the experiment's window, its outputs at the measurement times compared with the data.
// The weighted residuals r_k = (model_k - data_k) / sigma_k and, when asked, their Jacobian
// dr/dtheta: forward sensitivities (IDAS, solvers/sensitivity.hpp) or central differences of
// whole simulations (the checked fallback).
#include <functional>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "netlists/fit_spec.hpp"
#include "solvers/simulation_options.hpp"

namespace hydromech::solvers::fit {

/// The measured points of an experiment, flattened: column c at time t_k is point k * C + c.
struct MeasuredPoints {
  std::vector<double> t;                  // measurement times inside the window (s)
  std::vector<double> value;              // SI, per point
  std::vector<double> sigma;              // SI, per point
  std::vector<int> column;                // FitColumn index, per point
  std::vector<double> display_scale;      // per FitColumn: SI value of one unit of the CSV column
  std::vector<std::string> display_unit;  // per FitColumn: the CSV column's unit ("" SI / none)
};

/// Reads the experiment's CSV (its first column is the time) into e.measured; throws
/// core::InputError naming the file or the spec path of a column the CSV does not have.
void ReadExperimentData(netlists::FitExperiment& e);

/// The model's prediction at the measurement points: values (SI) and, with a Jacobian,
/// d value / d theta_j (SI per SI) in jacobian[point * n + j].
struct Prediction {
  std::vector<double> value;
  std::vector<double> jacobian;
  long steps = 0;  // solver steps of the runs it took
};

using SettingsFn = std::function<SimulationOptions(const SimulationOptions&)>;

class ExperimentModel {
 public:
  /// Checks the experiment once (loads the netlist at the start values, finds every output);
  /// throws core::InputError for a bad column, output or window.
  ExperimentModel(const netlists::FitSpec& spec, int experiment, const core::Registry& registry,
                  const SettingsFn& settings);

  const MeasuredPoints& points() const { return points_; }
  /// A study's synthetic data: new measured values (SI) at the same points.
  void ReplaceValues(const std::vector<double>& values) { points_.value = values; }
  const netlists::FitExperiment& experiment() const { return spec_.experiments[experiment_]; }
  int num_parameters() const { return static_cast<int>(spec_.parameters.size()); }
  const SimulationOptions& options() const { return options_; }

  /// The values at theta (SI). Throws core::SolverError or core::InputError when a run fails.
  Prediction Predict(const std::vector<double>& theta) const { return Plain(theta); }
  /// The values and the Jacobian by kForward or kCentralDifferences (sensitivity_check's
  /// ChooseMethods resolves kAuto).
  Prediction PredictWith(const std::vector<double>& theta, netlists::SensitivityMethod method) const;
  /// The model's trace of each fitted column at the simulation's output times (for the plots):
  /// times and, per FitColumn, SI values.
  void Trace(const std::vector<double>& theta, std::vector<double>& t, std::vector<std::vector<double>>& values) const;

 private:
  Prediction Plain(const std::vector<double>& theta) const;
  Prediction Forward(const std::vector<double>& theta) const;
  Prediction CentralDifferences(const std::vector<double>& theta) const;

  const netlists::FitSpec& spec_;
  int experiment_;
  const core::Registry& registry_;
  SettingsFn settings_;
  SimulationOptions options_;  // at the start values: t_end cut to the last measurement
  MeasuredPoints points_;
};

}  // namespace hydromech::solvers::fit
