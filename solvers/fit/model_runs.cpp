#include "solvers/fit/model_runs.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "solvers/fit/experiment_model.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers::fit {

ModelRun::ModelRun(const netlists::FitSpec& spec, const netlists::FitExperiment& e, const std::vector<double>& theta,
                   const core::Registry& registry)
    : net(netlists::LoadNetlistText(netlists::ExperimentNetlistText(spec), spec.path + " (" + e.name + ")",
                                    netlists::ExperimentOverrides(spec, e, theta), registry, spec.dir)) {}

std::vector<ColumnProbe> FindColumnProbes(const netlists::LoadedNetlist& net, const netlists::FitExperiment& e) {
  std::vector<ColumnProbe> out;
  for (const netlists::FitColumn& c : e.columns) {
    ColumnProbe p;
    const auto it = std::find_if(net.outputs.begin(), net.outputs.end(),
                                 [&](const netlists::OutputSpec& o) { return o.name == c.output; });
    if (it != net.outputs.end()) {
      p.probe = net.probes[static_cast<size_t>(it - net.outputs.begin())];
      p.unit = it->unit;
      p.factor = it->scale * (it->unit.empty() ? 1.0 : core::ParseUnit(it->unit).scale);
    } else {
      try {
        p.probe = netlists::FindOutputProbe(*net.network, c.output);
      } catch (const core::InputError& err) {
        throw core::InputError(c.path + ".output: \"" + c.output + "\" is neither an output of the netlist nor a probe (" +
                               err.what() + ")");
      }
      p.unit = net.network->ProbeUnit(p.probe);
    }
    out.push_back(p);
  }
  return out;
}

double ParameterScale(const netlists::FitParameter& p) {
  if (p.start != 0.0) return std::abs(p.start);
  if (std::isfinite(p.upper - p.lower) && p.upper - p.lower < 1e300) return p.upper - p.lower;
  return 1.0;
}

namespace {

/// Index of the output row at or before t, and the weight of the next row.
std::pair<size_t, double> Bracket(const std::vector<double>& t, double tk) {
  auto it = std::upper_bound(t.begin(), t.end(), tk);
  if (it == t.begin()) return {0, 0.0};
  size_t i = static_cast<size_t>(it - t.begin()) - 1;
  if (i + 1 >= t.size()) return {t.size() - 1, 0.0};
  const double w = (tk - t[i]) / (t[i + 1] - t[i]);
  return {i, w < 1e-9 ? 0.0 : w};
}

}  // namespace

std::vector<double> Trajectory::At(const MeasuredPoints& points) const {
  std::vector<double> out(points.t.size());
  for (size_t k = 0; k < out.size(); ++k) {
    const auto [i, w] = Bracket(t, points.t[k]);
    const int c = points.column[k];
    out[k] = w == 0.0 ? Value(i, c) : (1.0 - w) * Value(i, c) + w * Value(i + 1, c);
  }
  return out;
}

std::vector<double> Trajectory::JacobianAt(const MeasuredPoints& points) const {
  std::vector<double> out(points.t.size() * static_cast<size_t>(n));
  for (size_t k = 0; k < points.t.size(); ++k) {
    const auto [i, w] = Bracket(t, points.t[k]);
    const size_t c = static_cast<size_t>(points.column[k]);
    for (int j = 0; j < n; ++j) {
      const double a = sens[(i * columns + c) * n + j];
      const double b = w == 0.0 ? a : sens[((i + 1) * columns + c) * n + j];
      out[k * n + j] = (1.0 - w) * a + w * b;
    }
  }
  return out;
}

Trajectory SimulateColumns(const ModelRun& run, const netlists::FitExperiment& e, const SimulationOptions& options,
                           int n) {
  const std::vector<ColumnProbe> probes = FindColumnProbes(run.net, e);
  const core::Network& net = *run.net.network;
  Trajectory traj;
  traj.columns = static_cast<int>(probes.size());
  traj.n = n;
  const SolverStats stats = Simulate(net, options, [&](double t, const double* y, const double* yp, const core::Discrete& d) {
    traj.t.push_back(t);
    for (const ColumnProbe& p : probes) traj.value.push_back(p.factor * net.Evaluate(p.probe, t, y, yp, &d));
  });
  traj.steps = stats.steps;
  return traj;
}

}  // namespace hydromech::solvers::fit
