#pragma once
// Parameter estimation (docs/fitting.md): bounded trust-region least squares with Ceres
// Solver (Levenberg-Marquardt) on the weighted residuals of every experiment, the Jacobian
// from the experiments' sensitivities; then the Gauss-Newton covariance s^2 (J^T J)^-1, the
// correlations and the warnings an engineer needs: pairs the data cannot separate, a
// near-singular J^T J, an estimate on its bound.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/registry.hpp"
#include "netlists/fit_spec.hpp"
#include "solvers/fit/experiment_model.hpp"

namespace hydromech::solvers::fit {

struct FitOptions {
  SettingsFn settings;  // the CLI's simulation flags over each experiment's netlist settings
  int jobs = 1;         // experiments simulated in parallel
  std::function<void(const std::string&)> log;  // one line per iteration (nullptr: quiet)
};

struct ParameterEstimate {
  std::string name, unit;  // unit: the spec's ("%"; "" SI)
  double scale = 1.0;      // SI value of one unit
  double start = 0.0, estimate = 0.0, se = 0.0, lower = 0.0, upper = 0.0, truth = 0.0;  // SI; se inf: not determined
  bool at_bound = false;
};

struct ColumnResidual {
  std::string experiment, column, unit;  // unit: the CSV column's
  int points = 0;
  double rms = 0.0, mean = 0.0, max_abs = 0.0;  // in the column's unit
  double rms_over_sigma = 0.0;                  // ~1 when sigma is the noise level
};

/// What the covariance analysis finds from the weighted Jacobian J (m x n, dr/dtheta in SI).
struct Covariance {
  Eigen::MatrixXd covariance;   // s^2 (J^T J)^-1, pseudo-inverse where J^T J is singular
  Eigen::MatrixXd correlation;
  std::vector<double> se;       // inf where the data leave a parameter undetermined
  double condition = 0.0;       // of the column-equilibrated J^T J
  std::vector<std::string> warnings;
};
/// s2: 1 when the sigma are the noise levels, else the residual variance 2 cost / (m - n).
/// names: for the warnings.
Covariance AnalyseCovariance(const Eigen::MatrixXd& jacobian, double s2, const std::vector<std::string>& names,
                             double correlation_limit);

struct FitResult {
  std::vector<ParameterEstimate> parameters;
  Covariance covariance;
  std::vector<ColumnResidual> residuals;
  std::vector<std::string> warnings;  // the covariance's, then bounds and convergence
  std::vector<double> theta;          // the estimates, SI
  std::vector<std::vector<double>> fitted;  // per experiment: the model at its points (SI)
  double initial_cost = 0.0, cost = 0.0;  // 1/2 sum r^2
  double s2 = 0.0;                    // residual variance (reduced chi-square when sigma is the noise)
  int points = 0, dof = 0;
  int iterations = 0;
  bool polished = false;      // a Gauss-Newton step after the trust region (estimator.cpp Polish)
  double optimum_offset = 0;  // the linear model's optimum from the estimate, in standard errors
  bool converged = false;
  std::string termination;            // Ceres's message
  long evaluations = 0, failed_evaluations = 0, steps = 0;  // evaluations: the sets of simulations run
  long jacobians = 0;  // of those, the Jacobians (forward or central differences), the auto check's excluded
  int accepted = 0;    // points the trust region accepted, the start included: one Jacobian each
  double wall_seconds = 0.0;
  std::string sensitivities;          // per experiment: "steps: forward, static: central differences"
};

/// Builds the experiments (their data read), runs the estimation, analyses the result.
/// Throws core::InputError for a bad spec or data, core::SolverError when the model cannot be
/// simulated at the start values.
FitResult RunFit(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models, const FitOptions& options);

}  // namespace hydromech::solvers::fit
