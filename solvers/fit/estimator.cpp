#include "solvers/fit/estimator.hpp"

#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <memory>

#include "core/errors.hpp"
#include "solvers/fit/model_runs.hpp"
#include "solvers/fit/sensitivity_check.hpp"

namespace hydromech::solvers::fit {

namespace {

using Clock = std::chrono::steady_clock;

/// The residuals of every experiment in one Ceres cost function of the scaled parameters
/// x_j = theta_j / s_j (s_j: ParameterScale), so that the trust region sees sizes near 1.
/// A simulation that fails returns false: Ceres rejects the trial step and shrinks the region.
class FitCost final : public ceres::CostFunction {
 public:
  /// `choice`: each experiment's method, and (auto) its prediction at `theta0` (the start values
  /// as Evaluate computes them from x), which the first Jacobian takes instead of simulating again.
  FitCost(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models, MethodChoice choice,
          const std::vector<double>& theta0, int jobs)
      : models_(models), methods_(std::move(choice.methods)), jobs_(jobs) {
    int m = 0;
    for (const ExperimentModel& e : models) m += static_cast<int>(e.points().t.size());
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(spec.parameters.size()));
    for (const netlists::FitParameter& p : spec.parameters) scale_.push_back(ParameterScale(p));
    if (choice.at_theta.size() == models.size()) known_.push_back({theta0, std::move(choice.at_theta)});
  }

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override {
    const int n = static_cast<int>(scale_.size());
    std::vector<double> theta(n);
    for (int j = 0; j < n; ++j) theta[j] = x[0][j] * scale_[j];
    const bool jac = jacobians != nullptr && jacobians[0] != nullptr;
    std::vector<Prediction> p;
    try {
      p = PredictAll(theta, jac);
    } catch (const std::exception& e) {
      ++failed_;
      last_error_ = e.what();
      return false;
    }
    int k0 = 0;
    for (size_t e = 0; e < models_.size(); ++e) {
      const MeasuredPoints& pts = models_[e].points();
      for (size_t k = 0; k < pts.t.size(); ++k) {
        residuals[k0 + k] = (p[e].value[k] - pts.value[k]) / pts.sigma[k];
        for (int j = 0; jac && j < n; ++j) {
          jacobians[0][(k0 + k) * n + j] = p[e].jacobian[k * n + j] * scale_[j] / pts.sigma[k];
        }
      }
      k0 += static_cast<int>(pts.t.size());
    }
    return true;
  }

  double scale(int j) const { return scale_[j]; }
  long evaluations() const { return evaluations_; }
  long jacobians() const { return jacobians_; }
  long failed() const { return failed_; }
  long steps() const { return steps_; }
  const std::string& last_error() const { return last_error_; }

 private:
  /// The predictions at theta: a Jacobian already computed there (the start's, from auto; the
  /// estimate's, which Ceres computed at its last accepted step) is taken, not simulated again.
  std::vector<Prediction> PredictAll(const std::vector<double>& theta, bool jac) const {
    for (const auto& [at, predictions] : known_) {
      if (jac && at == theta) return predictions;
    }
    std::vector<Prediction> out(models_.size());
    if (jobs_ <= 1 || models_.size() == 1) {
      for (size_t e = 0; e < models_.size(); ++e) out[e] = PredictOne(e, theta, jac);
    } else {
      std::vector<std::future<Prediction>> running;
      for (size_t e = 0; e < models_.size(); ++e) {
        running.push_back(std::async(std::launch::async, [this, e, &theta, jac] { return PredictOne(e, theta, jac); }));
      }
      for (size_t e = 0; e < running.size(); ++e) out[e] = running[e].get();  // rethrows a run's error
    }
    ++evaluations_;
    jacobians_ += jac;
    for (const Prediction& p : out) steps_ += p.steps;
    if (jac) known_.push_back({theta, out});  // a few dozen at most: one per accepted step
    if (!jac) plain_ = {theta, out};
    return out;
  }

  Prediction PredictOne(size_t e, const std::vector<double>& theta, bool jac) const {
    if (!jac) return models_[e].Predict(theta);
    Prediction p = models_[e].PredictWith(theta, methods_[e]);
    WithPlainValues(e, theta, p);
    return p;
  }

  /// A forward run is another simulation than the plain runs at the trial points: its own step
  /// sequence and tolerance error (the small-steps fit's cost differs by 0.01-0.1 between the
  /// two at one point). So that the trust region compares one cost function with itself, every
  /// residual is a plain run's: the trial point's (Ceres evaluates the cost there just before
  /// the Jacobian), or one run more.
  void WithPlainValues(size_t e, const std::vector<double>& theta, Prediction& p) const {
    if (methods_[e] != netlists::SensitivityMethod::kForward) return;  // central differences: a plain centre
    if (plain_.first == theta) {
      p.value = plain_.second[e].value;
      return;
    }
    Prediction plain = models_[e].Predict(theta);
    p.value = std::move(plain.value);
    p.steps += plain.steps;
  }

  const std::vector<ExperimentModel>& models_;
  std::vector<netlists::SensitivityMethod> methods_;  // per experiment: forward or central differences
  int jobs_;
  std::vector<double> scale_;
  // Ceres evaluates one point at a time (num_threads = 1): no lock is needed.
  mutable std::vector<std::pair<std::vector<double>, std::vector<Prediction>>> known_;  // theta, its Jacobians
  mutable std::pair<std::vector<double>, std::vector<Prediction>> plain_;  // the last plain evaluation
  mutable long evaluations_ = 0, jacobians_ = 0, failed_ = 0, steps_ = 0;
  mutable std::string last_error_;
};

/// Logs each iteration and ends the fit once an accepted step lowers the cost by less than
/// kCostChange: the cost is half the weighted sum of squares, so the estimate is then within
/// sqrt(2 kCostChange) = 0.045 standard errors of the optimum, and what is left is the
/// simulations' own tolerance noise (a relative function tolerance cannot tell the two apart).
/// kRejections steps rejected in a row after the cost has fallen by 99 % end it too: the
/// trust region is then probing that noise.
class Iterations final : public ceres::IterationCallback {
 public:
  static constexpr double kCostChange = 1e-3;
  static constexpr int kRejections = 3;
  explicit Iterations(const std::function<void(const std::string&)>& log) : log_(log) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (log_) {
      char line[160];
      std::snprintf(line, sizeof line, "iteration %2d: cost %.8g, |step| %.3g, %s, %.1f s", s.iteration, s.cost,
                    s.step_norm, s.step_is_successful ? "accepted" : "rejected", s.cumulative_time_in_seconds);
      log_(line);
    }
    if (s.iteration == 0) initial_ = s.cost;
    rejected_ = s.step_is_successful ? 0 : rejected_ + 1;
    const bool small = s.iteration > 0 && s.step_is_successful && s.cost_change >= 0.0 && s.cost_change < kCostChange;
    if (small || (rejected_ >= kRejections && s.cost < 0.01 * initial_)) {
      settled_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool settled() const { return settled_; }

 private:
  std::function<void(const std::string&)> log_;
  bool settled_ = false;
  int rejected_ = 0;
  double initial_ = 0.0;
};

ceres::Solver::Options SolverOptions(const netlists::FitSpec& spec) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  // No projected line search on the bounded problem: it evaluates the Jacobian (a forward run)
  // at every trial point, the rejected ones too, and Ceres's own source calls it "not terribly
  // effective" (ceres-solver issue 187). The box still holds: each trial point is projected onto it.
  o.max_num_line_search_step_size_iterations = 0;
  o.max_num_iterations = spec.max_iterations;
  o.function_tolerance = 1e-10;
  o.parameter_tolerance = 1e-9;
  o.gradient_tolerance = 1e-12;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.update_state_every_iteration = false;
  return o;
}

void Residuals(const std::vector<ExperimentModel>& models, const std::vector<double>& r, FitResult& out) {
  size_t k0 = 0;
  for (const ExperimentModel& m : models) {
    const MeasuredPoints& pts = m.points();
    for (size_t c = 0; c < m.experiment().columns.size(); ++c) {
      ColumnResidual cr;
      cr.experiment = m.experiment().name;
      cr.column = m.experiment().columns[c].column;
      cr.unit = pts.display_unit[c];
      double sum = 0.0, sum2 = 0.0, sum_n2 = 0.0;
      for (size_t k = 0; k < pts.t.size(); ++k) {
        if (pts.column[k] != static_cast<int>(c)) continue;
        const double d = r[k0 + k] * pts.sigma[k] / pts.display_scale[c];
        ++cr.points;
        sum += d;
        sum2 += d * d;
        sum_n2 += r[k0 + k] * r[k0 + k];
        cr.max_abs = std::max(cr.max_abs, std::abs(d));
      }
      if (cr.points > 0) {
        cr.mean = sum / cr.points;
        cr.rms = std::sqrt(sum2 / cr.points);
        cr.rms_over_sigma = std::sqrt(sum_n2 / cr.points);
      }
      out.residuals.push_back(cr);
    }
    std::vector<double> fitted(pts.t.size());
    for (size_t k = 0; k < pts.t.size(); ++k) fitted[k] = pts.value[k] + r[k0 + k] * pts.sigma[k];
    out.fitted.push_back(std::move(fitted));
    k0 += pts.t.size();
  }
}

void Estimates(const netlists::FitSpec& spec, FitResult& out) {
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    const netlists::FitParameter& p = spec.parameters[j];
    ParameterEstimate e{p.name, p.unit, p.scale, p.start, out.theta[j], out.covariance.se[j], p.lower, p.upper, p.truth};
    const double tol = 1e-6 * ParameterScale(p);
    e.at_bound = out.theta[j] - p.lower <= tol || p.upper - out.theta[j] <= tol;
    if (e.at_bound) {
      out.warnings.push_back(p.name + " is on its " + std::string(out.theta[j] - p.lower <= tol ? "lower" : "upper") +
                             " bound: the data pull it further; its standard error assumes it is free");
    }
    out.parameters.push_back(e);
  }
}

}  // namespace

Covariance AnalyseCovariance(const Eigen::MatrixXd& jacobian, double s2, const std::vector<std::string>& names,
                             double correlation_limit) {
  const Eigen::Index n = jacobian.cols();
  Covariance c;
  Eigen::VectorXd d(n);  // column equilibration: the condition number of the shape, not of the units
  for (Eigen::Index j = 0; j < n; ++j) {
    const double norm = jacobian.col(j).norm();
    d(j) = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  const Eigen::MatrixXd js = jacobian * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(js.transpose() * js);
  const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
  const double lmax = std::max(lambda(n - 1), 1e-300);
  c.condition = lambda(0) > 0.0 ? lmax / lambda(0) : std::numeric_limits<double>::infinity();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(n);
  std::vector<char> undetermined(n, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lambda(i) > 1e-12 * lmax) {
      inv(i) = 1.0 / lambda(i);
      continue;
    }
    for (Eigen::Index j = 0; j < n; ++j) undetermined[j] |= std::abs(eig.eigenvectors()(j, i)) > 1e-3;
  }
  const Eigen::MatrixXd vs = eig.eigenvectors();
  c.covariance = s2 * d.asDiagonal() * (vs * inv.asDiagonal() * vs.transpose()) * d.asDiagonal();
  c.correlation = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    c.se.push_back(undetermined[i] ? std::numeric_limits<double>::infinity() : std::sqrt(c.covariance(i, i)));
    for (Eigen::Index j = 0; j < n; ++j) {
      const double den = std::sqrt(c.covariance(i, i) * c.covariance(j, j));
      if (i != j) c.correlation(i, j) = den > 0.0 ? c.covariance(i, j) / den : 0.0;
    }
  }
  if (c.condition > 1e8) {
    std::string dir;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double v = vs(j, 0);
      if (std::abs(v) < 0.1) continue;
      char term[96];
      std::snprintf(term, sizeof term, "%s%+.2f %s", dir.empty() ? "" : " ", v, names[j].c_str());
      dir += term;
    }
    char msg[128];
    std::snprintf(msg, sizeof msg, "J^T J is near-singular (condition number %.3g): ", c.condition);
    c.warnings.push_back(msg + std::string("the data do not determine the combination") + dir +
                         " (in units of each parameter's uncertainty); fix one of them or add an experiment that excites it");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if (std::abs(c.correlation(i, j)) <= correlation_limit) continue;
      char msg[64];
      std::snprintf(msg, sizeof msg, " (correlation %+.4f)", c.correlation(i, j));
      c.warnings.push_back(names[i] + " and " + names[j] + " cannot be separated by these data" + msg);
    }
  }
  return c;
}

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The weighted residuals and their Jacobian in the scaled parameters x.
struct Linearised {
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  double cost() const { return 0.5 * r.squaredNorm(); }
};

bool Linearise(const FitCost& cost, const std::vector<double>& x, Linearised& out) {
  const int m = cost.num_residuals(), n = static_cast<int>(x.size());
  std::vector<double> r(m), jac(static_cast<size_t>(m) * n);
  double* jacs[] = {jac.data()};
  const double* xs[] = {x.data()};
  if (!cost.Evaluate(xs, r.data(), jacs)) return false;
  out.r = Eigen::Map<const Eigen::VectorXd>(r.data(), m);
  out.J = Eigen::Map<const RowMajor>(jac.data(), m, n);
  return true;
}

/// The Gauss-Newton step from `at`, kept inside the box; its predicted cost decrease in `decrease`.
/// Columns are equilibrated and a direction the data do not determine (eigenvalue below 1e-12
/// of the largest) gets no step.
Eigen::VectorXd GaussNewtonStep(const Linearised& at, const std::vector<double>& x, const std::vector<double>& lower,
                                const std::vector<double>& upper, double& decrease) {
  const Eigen::Index n = at.J.cols();
  Eigen::VectorXd d(n);
  for (Eigen::Index j = 0; j < n; ++j) d(j) = at.J.col(j).norm() > 0.0 ? 1.0 / at.J.col(j).norm() : 1.0;
  const Eigen::MatrixXd js = at.J * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(js.transpose() * js);
  const Eigen::VectorXd g = js.transpose() * at.r;
  const double lmax = std::max(eig.eigenvalues()(n - 1), 1e-300);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double l = eig.eigenvalues()(i);
    if (l > 1e-12 * lmax) z -= eig.eigenvectors().col(i) * (eig.eigenvectors().col(i).dot(g) / l);
  }
  Eigen::VectorXd step = d.asDiagonal() * z;
  for (Eigen::Index j = 0; j < n; ++j) step(j) = std::clamp(x[j] + step(j), lower[j], upper[j]) - x[j];
  decrease = at.cost() - 0.5 * (at.r + at.J * step).squaredNorm();
  return step;
}

/// Near the optimum the trust region's acceptance test compares costs of different simulations
/// whose tolerance noise (0.1 in a cost of 2000 for the reduced brake system at rtol 1e-6) exceeds
/// the decrease of a step of a third of a standard error: it rejects good steps and stops short,
/// towards the start values (a 0.3-SE bias over 100 seeds). Within kPolishReach of the optimum
/// the linear model is the better judge: one Gauss-Newton step is taken without the test when it
/// predicts a decrease of at least kCostChange, and undone if the cost then rises by more than
/// kPolishNoise. Returns whether it was taken; `at` is then the new point's linearisation.
constexpr double kPolishReach = 2.0;  // predicted decrease: the estimate within 2 SE of the optimum
constexpr double kPolishNoise = 1.0;  // a cost increase read as nonlinearity, not noise
constexpr double kOffsetWarning = 0.5;  // standard errors
bool Polish(const FitCost& cost, const std::vector<double>& lower, const std::vector<double>& upper,
            std::vector<double>& x, Linearised& at, const std::function<void(const std::string&)>& log) {
  double decrease = 0.0;
  const Eigen::VectorXd step = GaussNewtonStep(at, x, lower, upper, decrease);
  if (!(decrease >= Iterations::kCostChange && decrease <= kPolishReach)) return false;
  std::vector<double> next(x);
  for (size_t j = 0; j < x.size(); ++j) next[j] += step(static_cast<Eigen::Index>(j));
  Linearised there;
  if (!Linearise(cost, next, there) || there.cost() > at.cost() + kPolishNoise) return false;
  if (log) {
    char line[160];
    std::snprintf(line, sizeof line, "polish: cost %.8g (predicted decrease %.3g), a Gauss-Newton step", there.cost(),
                  decrease);
    log(line);
  }
  x = std::move(next);
  at = std::move(there);
  return true;
}

/// How far the linear model at the estimate puts its optimum, in standard errors: sqrt(2 x its
/// predicted decrease). What remains after the polish is the simulations' tolerance noise.
double OptimumOffset(const Linearised& at, const std::vector<double>& x, const std::vector<double>& lower,
                     const std::vector<double>& upper) {
  double decrease = 0.0;
  GaussNewtonStep(at, x, lower, upper, decrease);
  return std::sqrt(2.0 * std::max(0.0, decrease));
}

/// The trust region from x (scaled parameters) to Ceres's estimate, in the box [lower, upper].
ceres::Solver::Summary Minimise(const netlists::FitSpec& spec, FitCost& cost, const std::vector<double>& lower,
                                const std::vector<double>& upper, std::vector<double>& x, Iterations& iterations) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&cost, nullptr, x.data());
  for (size_t j = 0; j < x.size(); ++j) {
    const netlists::FitParameter& p = spec.parameters[j];  // +-1e300: no bound
    const int k = static_cast<int>(j);
    if (p.lower > -1e300) problem.SetParameterLowerBound(x.data(), k, lower[j]);
    if (p.upper < 1e300) problem.SetParameterUpperBound(x.data(), k, upper[j]);
  }
  ceres::Solver::Options o = SolverOptions(spec);
  o.callbacks.push_back(&iterations);
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  return summary;
}

/// The estimate's statistics: covariance at the Jacobian `at`, residuals, and the warnings.
void Analyse(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models, const FitCost& cost,
             const Linearised& at, FitResult& out) {
  const int n = static_cast<int>(spec.parameters.size()), m = cost.num_residuals();
  Eigen::MatrixXd J_si = at.J;
  for (int j = 0; j < n; ++j) J_si.col(j) /= cost.scale(j);  // dr/dx_j -> dr/dtheta_j
  out.points = m;
  out.dof = std::max(1, m - n);
  out.cost = at.cost();
  out.s2 = 2.0 * out.cost / out.dof;
  std::vector<std::string> names;
  for (const netlists::FitParameter& p : spec.parameters) names.push_back(p.name);
  out.covariance = AnalyseCovariance(J_si, spec.errors_from_residuals ? out.s2 : 1.0, names, spec.correlation_limit);
  out.warnings.insert(out.warnings.begin(), out.covariance.warnings.begin(), out.covariance.warnings.end());
  char msg[256];
  if (!spec.errors_from_residuals && (out.s2 > 2.0 || out.s2 < 0.5)) {
    std::snprintf(msg, sizeof msg,
                  "the residuals are %.3g times the stated noise (s^2 = %.3g): the columns' sigma are not the noise "
                  "levels, or the model misses something; the standard errors assume the sigma",
                  std::sqrt(out.s2), out.s2);
    out.warnings.push_back(msg);
  }
  if (out.optimum_offset > kOffsetWarning) {
    std::snprintf(msg, sizeof msg,
                  "the simulations' tolerance noise moves the optimum by about %.2g standard errors (the linear model "
                  "at the estimate): tighten rtol for estimates as precise as their errors",
                  out.optimum_offset);
    out.warnings.push_back(msg);
  }
  Estimates(spec, out);
  Residuals(models, std::vector<double>(at.r.data(), at.r.data() + m), out);
}

}  // namespace

FitResult RunFit(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models, const FitOptions& options) {
  const Clock::time_point start = Clock::now();
  const int n = static_cast<int>(spec.parameters.size());
  std::vector<double> theta0;
  for (const netlists::FitParameter& p : spec.parameters) theta0.push_back(p.start / ParameterScale(p) * ParameterScale(p));
  MethodChoice choice = ChooseMethods(spec, models, theta0);
  FitResult out;
  out.warnings = choice.notes;
  for (size_t e = 0; e < models.size(); ++e) {
    const bool forward = choice.methods[e] == netlists::SensitivityMethod::kForward;
    out.sensitivities += (e ? ", " : "") + models[e].experiment().name + ": " + (forward ? "forward" : "central differences");
  }
  const auto cost = std::make_unique<FitCost>(spec, models, std::move(choice), theta0, options.jobs);
  std::vector<double> x(n), lower, upper;  // scaled parameters and their box
  for (int j = 0; j < n; ++j) {
    x[j] = spec.parameters[j].start / cost->scale(j);
    lower.push_back(spec.parameters[j].lower / cost->scale(j));
    upper.push_back(spec.parameters[j].upper / cost->scale(j));
  }
  Iterations iterations(options.log);
  const ceres::Solver::Summary summary = Minimise(spec, *cost, lower, upper, x, iterations);
  if (summary.termination_type == ceres::FAILURE && summary.iterations.empty()) {
    throw core::SolverError("fit: the model fails at the start values: " + cost->last_error());
  }
  Linearised at;  // at Ceres's estimate: the Jacobian of its accepted step, not simulated again
  if (!Linearise(*cost, x, at)) throw core::SolverError("fit: the model fails at the estimate: " + cost->last_error());
  out.polished = Polish(*cost, lower, upper, x, at, options.log);
  out.optimum_offset = OptimumOffset(at, x, lower, upper);
  for (int j = 0; j < n; ++j) out.theta.push_back(x[j] * cost->scale(j));
  Analyse(spec, models, *cost, at, out);
  out.initial_cost = summary.initial_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.converged = summary.termination_type == ceres::CONVERGENCE || iterations.settled();
  out.termination = iterations.settled() ? "the cost no longer falls by 0.001 (0.045 standard errors) beyond the "
                                           "simulations' tolerance noise"
                                         : summary.message;
  if (!out.converged) out.warnings.push_back("the fit did not converge: " + summary.message);
  out.evaluations = cost->evaluations();
  out.jacobians = cost->jacobians();
  out.accepted = summary.num_successful_steps;
  out.failed_evaluations = cost->failed();
  out.steps = cost->steps();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace hydromech::solvers::fit
