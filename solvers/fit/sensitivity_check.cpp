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

std::string CompareSensitivities(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models) {
  std::vector<double> theta;
  for (const netlists::FitParameter& p : spec.parameters) theta.push_back(p.start);
  const int n = static_cast<int>(theta.size());
  std::string out = "experiment  column  parameter  max|forward|  max|forward - central| / max|forward|\n";
  char line[256];
  for (const ExperimentModel& m : models) {
    auto t0 = std::chrono::steady_clock::now();
    const Prediction f = m.PredictWith(theta, netlists::SensitivityMethod::kForward);
    const double t_forward = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const Prediction c = m.PredictWith(theta, netlists::SensitivityMethod::kCentralDifferences);
    const double t_central = Seconds(t0);
    const MeasuredPoints& pts = m.points();
    for (size_t col = 0; col < m.experiment().columns.size(); ++col) {
      for (int j = 0; j < n; ++j) {
        double big = 0.0, diff = 0.0;
        for (size_t k = 0; k < pts.t.size(); ++k) {
          if (pts.column[k] != static_cast<int>(col)) continue;
          big = std::max(big, std::abs(f.jacobian[k * n + j]));
          diff = std::max(diff, std::abs(f.jacobian[k * n + j] - c.jacobian[k * n + j]));
        }
        std::snprintf(line, sizeof line, "%s  %s  %s  %.6g  %.3g\n", m.experiment().name.c_str(),
                      m.experiment().columns[col].column.c_str(), spec.parameters[j].name.c_str(), big,
                      big > 0.0 ? diff / big : diff);
        out += line;
      }
    }
    std::snprintf(line, sizeof line, "%s: forward %.3f s (%ld steps), central differences %.3f s (%ld steps)\n",
                  m.experiment().name.c_str(), t_forward, f.steps, t_central, c.steps);
    out += line;
  }
  return out;
}

}  // namespace hydromech::solvers::fit
