#include "solvers/fit/experiment_model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "solvers/fit/model_runs.hpp"
#include "solvers/output_file.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers::fit {

namespace {

/// The CSV column's index in the series; throws naming the spec path when it has none.
int FindColumn(const Series& s, const netlists::FitColumn& c, const std::string& file) {
  for (size_t i = 0; i < s.names.size(); ++i) {
    if (s.names[i] == c.column) return static_cast<int>(i);
  }
  std::string have;
  for (const std::string& n : s.names) have += (have.empty() ? "" : ", ") + n;
  throw core::InputError(c.path + ": " + file + " has no column \"" + c.column + "\" (it has: " + have + ")");
}

/// The finest spacing of the measurement times: the simulation's output interval.
double FinestSpacing(const std::vector<double>& t, double span) {
  double dt = span;
  for (size_t k = 1; k < t.size(); ++k) {
    if (t[k] > t[k - 1]) dt = std::min(dt, t[k] - t[k - 1]);
  }
  return std::max(dt, span * 1e-6);
}

}  // namespace

void ReadExperimentData(netlists::FitExperiment& e) {
  try {
    e.measured = ReadCsv(e.data);
  } catch (const core::InputError& err) {
    throw core::InputError(e.path + ".data: " + err.what());
  }
  if (e.measured.t.empty()) throw core::InputError(e.path + ".data: " + e.data + " has no rows");
}

ExperimentModel::ExperimentModel(const netlists::FitSpec& spec, int experiment, const core::Registry& registry,
                                 const SettingsFn& settings)
    : spec_(spec), experiment_(experiment), registry_(registry), settings_(settings) {
  const netlists::FitExperiment& e = spec_.experiments[experiment_];
  std::vector<double> start;
  for (const netlists::FitParameter& p : spec.parameters) start.push_back(p.start);
  std::optional<ModelRun> run;
  try {
    run.emplace(spec_, e, start, registry_);
  } catch (const core::InputError& err) {
    throw core::InputError(e.path + ": the netlist at the start values: " + err.what());
  }
  options_ = settings_ ? settings_(run->net.simulation) : run->net.simulation;
  const std::vector<ColumnProbe> probes = FindColumnProbes(run->net, e);
  const Series& s = e.measured;
  std::vector<int> index;
  for (const netlists::FitColumn& c : e.columns) index.push_back(FindColumn(s, c, e.data));
  for (size_t c = 0; c < e.columns.size(); ++c) {
    const std::string unit = s.units.empty() ? "" : s.units[index[c]];
    points_.display_unit.push_back(unit.empty() ? probes[c].unit : unit);
    points_.display_scale.push_back(points_.display_unit.back().empty() ? 1.0
                                                                        : core::ParseUnit(points_.display_unit.back()).scale);
  }
  for (size_t k = 0; k < s.t.size(); ++k) {
    if (s.t[k] < e.from || s.t[k] > e.to || s.t[k] < options_.t0) continue;
    for (size_t c = 0; c < e.columns.size(); ++c) {
      const double v = s.columns[index[c]][k];
      if (!std::isfinite(v)) continue;  // a gap in the record
      points_.t.push_back(s.t[k]);
      points_.value.push_back(v * points_.display_scale[c]);
      points_.sigma.push_back(e.columns[c].sigma);
      points_.column.push_back(static_cast<int>(c));
    }
  }
  if (points_.t.empty()) {
    throw core::InputError(e.path + ": no measurement inside the window (from t0 = " + core::RoundTripText(options_.t0) +
                           " s)");
  }
  const double t_last = *std::max_element(points_.t.begin(), points_.t.end());
  if (!(t_last > options_.t0)) throw core::InputError(e.path + ": every measurement is at t0; nothing to simulate");
  options_.t_end = t_last;
  std::vector<double> times(points_.t);
  std::sort(times.begin(), times.end());
  options_.output_interval = FinestSpacing(times, t_last - options_.t0);
  options_.reduce = false;  // the sensitivities are of the whole network
}

Prediction ExperimentModel::PredictWith(const std::vector<double>& theta, netlists::SensitivityMethod method) const {
  if (method == netlists::SensitivityMethod::kAuto) throw core::InputError("fit: sensitivities \"auto\" is resolved per experiment first");
  return method == netlists::SensitivityMethod::kForward ? Forward(theta) : CentralDifferences(theta);
}

Prediction ExperimentModel::Plain(const std::vector<double>& theta) const {
  const ModelRun run(spec_, experiment(), theta, registry_);
  const Trajectory traj = SimulateColumns(run, experiment(), options_, 0);
  Prediction out;
  out.value = traj.At(points_);
  out.steps = traj.steps;
  return out;
}

Prediction ExperimentModel::CentralDifferences(const std::vector<double>& theta) const {
  Prediction out = Plain(theta);
  const int n = num_parameters();
  const size_t m = out.value.size();
  out.jacobian.assign(m * n, 0.0);
  const double relative = std::max(1e-6, std::cbrt(options_.rtol));  // truncation h^2 against noise rtol / h
  for (int j = 0; j < n; ++j) {
    const netlists::FitParameter& p = spec_.parameters[j];
    const double h = relative * std::max(std::abs(theta[j]), ParameterScale(p));
    std::vector<double> up(theta), down(theta);
    const bool can_up = theta[j] + h <= p.upper, can_down = theta[j] - h >= p.lower;
    if (can_up) up[j] += h;
    if (can_down) down[j] -= h;
    const Prediction a = can_up ? Plain(up) : out;
    const Prediction b = can_down ? Plain(down) : out;
    const double span = (can_up ? h : 0.0) + (can_down ? h : 0.0);
    for (size_t k = 0; k < m; ++k) out.jacobian[k * n + j] = (a.value[k] - b.value[k]) / span;
    out.steps += (can_up ? a.steps : 0) + (can_down ? b.steps : 0);
  }
  return out;
}

void ExperimentModel::Trace(const std::vector<double>& theta, std::vector<double>& t,
                            std::vector<std::vector<double>>& values) const {
  const ModelRun run(spec_, experiment(), theta, registry_);
  const Trajectory traj = SimulateColumns(run, experiment(), options_, 0);
  t = traj.t;
  values.assign(experiment().columns.size(), {});
  for (size_t c = 0; c < values.size(); ++c) {
    for (size_t r = 0; r < traj.t.size(); ++r) values[c].push_back(traj.Value(r, static_cast<int>(c)));
  }
}

}  // namespace hydromech::solvers::fit

