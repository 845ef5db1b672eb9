#include "solvers/fit/sensitivity_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace hydromech::solvers::fit {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

Disagreement CompareOne(const ExperimentModel& m, const std::vector<double>& theta) {
  Disagreement d;
  auto t0 = std::chrono::steady_clock::now();
  d.forward = m.PredictWith(theta, netlists::SensitivityMethod::kForward);
  const Prediction& f = d.forward;
  d.forward_seconds = Seconds(t0);
  t0 = std::chrono::steady_clock::now();
  d.central = m.PredictWith(theta, netlists::SensitivityMethod::kCentralDifferences);
  const Prediction& c = d.central;
  d.central_seconds = Seconds(t0);
  d.forward_steps = f.steps;
  d.central_steps = c.steps;
  const int n = m.num_parameters();
  const size_t columns = m.experiment().columns.size();
  d.relative.assign(columns, std::vector<double>(n, 0.0));
  d.largest.assign(columns, std::vector<double>(n, 0.0));
  std::vector<std::vector<double>> diff(columns, std::vector<double>(n, 0.0));
  const MeasuredPoints& pts = m.points();
  for (size_t k = 0; k < pts.t.size(); ++k) {
    const size_t col = static_cast<size_t>(pts.column[k]);
    for (int j = 0; j < n; ++j) {
      d.largest[col][j] = std::max(d.largest[col][j], std::abs(f.jacobian[k * n + j]));
      diff[col][j] = std::max(diff[col][j], std::abs(f.jacobian[k * n + j] - c.jacobian[k * n + j]));
    }
  }
  for (size_t col = 0; col < columns; ++col) {
    for (int j = 0; j < n; ++j) {
      d.relative[col][j] = d.largest[col][j] > 0.0 ? diff[col][j] / d.largest[col][j] : diff[col][j];
      if (d.relative[col][j] > d.worst) d.worst = d.relative[col][j], d.worst_column = static_cast<int>(col), d.worst_parameter = j;
    }
  }
  return d;
}

std::string CompareSensitivities(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models) {
  std::vector<double> theta;
  for (const netlists::FitParameter& p : spec.parameters) theta.push_back(p.start);
  std::string out = "experiment  column  parameter  max|forward|  max|forward - central| / max|forward|\n";
  char line[256];
  for (const ExperimentModel& m : models) {
    const Disagreement d = CompareOne(m, theta);
    for (size_t col = 0; col < d.relative.size(); ++col) {
      for (size_t j = 0; j < theta.size(); ++j) {
        std::snprintf(line, sizeof line, "%s  %s  %s  %.6g  %.3g\n", m.experiment().name.c_str(),
                      m.experiment().columns[col].column.c_str(), spec.parameters[j].name.c_str(), d.largest[col][j],
                      d.relative[col][j]);
        out += line;
      }
    }
    std::snprintf(line, sizeof line, "%s: forward %.3f s (%ld steps), central differences %.3f s (%ld steps)\n",
                  m.experiment().name.c_str(), d.forward_seconds, d.forward_steps, d.central_seconds, d.central_steps);
    out += line;
  }
  return out;
}

MethodChoice ChooseMethods(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models,
                           const std::vector<double>& theta) {
  MethodChoice choice;
  for (const ExperimentModel& m : models) {
    if (spec.sensitivities != netlists::SensitivityMethod::kAuto) {
      choice.methods.push_back(spec.sensitivities);
      continue;
    }
    Disagreement d = CompareOne(m, theta);
    const bool forward = d.worst <= kAutoAgreement;
    if (forward) d.forward.value = std::move(d.central.value);  // the plain run at theta (FitCost's residuals)
    choice.at_theta.push_back(std::move(forward ? d.forward : d.central));
    choice.methods.push_back(forward ? netlists::SensitivityMethod::kForward
                                     : netlists::SensitivityMethod::kCentralDifferences);
    if (!forward) {
      char line[384];
      std::snprintf(line, sizeof line,
                    "experiment %s: forward sensitivities disagree with central differences by %.2g (d %s / d %s) at "
                    "the start values, so its Jacobian is central differences (events where y' jumps: "
                    "docs/fitting.md)",
                    m.experiment().name.c_str(), d.worst, m.experiment().columns[d.worst_column].column.c_str(),
                    spec.parameters[d.worst_parameter].name.c_str());
      choice.notes.push_back(line);
    }
  }
  return choice;
}

}  // namespace hydromech::solvers::fit
