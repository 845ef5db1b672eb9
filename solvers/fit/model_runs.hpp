#pragma once
// The pieces of an experiment's simulation (solvers/fit/experiment_model.hpp): the netlist
// loaded at theta, the probes of the fitted columns, and the columns' trajectory at the
// output times with, for forward sensitivities, their derivatives by the parameters.
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "netlists/fit_spec.hpp"
#include "solvers/simulation_options.hpp"

namespace hydromech::solvers::fit {

struct MeasuredPoints;

/// The netlist of an experiment at theta (SI).
struct ModelRun {
  ModelRun(const netlists::FitSpec& spec, const netlists::FitExperiment& e, const std::vector<double>& theta,
           const core::Registry& registry);
  netlists::LoadedNetlist net;
};

/// A fitted column's probe: SI value = factor * Network::Evaluate(probe).
struct ColumnProbe {
  core::Network::Probe probe;
  double factor = 1.0;  // the output's sign or count
  std::string unit;     // the output's display unit (the SI unit of a bare probe)
};
/// Throws core::InputError naming the column's spec path for an output the netlist lacks.
std::vector<ColumnProbe> FindColumnProbes(const netlists::LoadedNetlist& net, const netlists::FitExperiment& e);

/// The typical size of a parameter where its value may be zero: |start|, else its bound span, else 1.
double ParameterScale(const netlists::FitParameter& p);

/// The fitted columns at the simulation's output times, and their derivatives by each of
/// `n` parameters (n = 0: none): value[r * C + c], sens[(r * C + c) * n + j].
struct Trajectory {
  std::vector<double> t;
  int columns = 0, n = 0;
  std::vector<double> value, sens;
  long steps = 0;
  double Value(size_t row, int c) const { return value[row * columns + c]; }
  /// Linear interpolation at the measurement times (exact on the output grid).
  std::vector<double> At(const MeasuredPoints& points) const;
  std::vector<double> JacobianAt(const MeasuredPoints& points) const;
};

/// A plain simulation of the run's columns (throws SolverError / InputError).
Trajectory SimulateColumns(const ModelRun& run, const netlists::FitExperiment& e, const SimulationOptions& options,
                           int n);

}  // namespace hydromech::solvers::fit
