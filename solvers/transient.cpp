#include "solvers/transient.hpp"

#include <ida/ida.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/steady_state.hpp"
#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

namespace {

int IdaResidual(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  const auto* ws = static_cast<const SundialsWorkspace*>(user);
  ws->Residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  const double* f = N_VGetArrayPointer(r);
  for (sunindextype i = 0, n = N_VGetLength(r); i < n; ++i) {
    if (!std::isfinite(f[i])) return 1;  // recoverable: IDA retries with a smaller step
  }
  return 0;
}

int IdaJacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J, void* user, N_Vector,
                N_Vector, N_Vector) {
  const auto* ws = static_cast<const SundialsWorkspace*>(user);
  ws->FillJacobian(J, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 1.0, cj);
  return 0;
}

class Ida {
 public:
  explicit Ida(const SundialsWorkspace& ws) : mem_(IDACreate(ws.context())) {
    if (mem_ == nullptr) throw core::SolverError("cannot create IDA");
    IDASetErrHandlerFn(mem_, CaptureSundialsError, &error_);
  }
  ~Ida() { IDAFree(&mem_); }
  void* get() const { return mem_; }
  const std::string& error() const { return error_; }

 private:
  void* mem_;
  std::string error_;
};

void Check(int flag, const char* what, const Ida& ida) {
  if (flag < 0) {
    throw core::SolverError(std::string(what) + " failed: " + IDAGetReturnFlagName(flag) +
                            (ida.error().empty() ? "" : " (" + ida.error() + ")"));
  }
}

std::string DescribeFailure(const core::ReducedDae& dae, const Ida& ida, const SundialsWorkspace& ws, int flag,
                            double t) {
  const core::Network& net = dae.network();
  const int n = dae.size();
  N_Vector weights = ws.NewVector();
  N_Vector errors = ws.NewVector();
  IDAGetErrWeights(ida.get(), weights);
  IDAGetEstLocalErrors(ida.get(), errors);
  double tcur = t;
  IDAGetCurrentTime(ida.get(), &tcur);
  std::vector<double> werr(n);
  for (int j = 0; j < n; ++j) werr[j] = std::abs(N_VGetArrayPointer(weights)[j] * N_VGetArrayPointer(errors)[j]);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return werr[a] > werr[b]; });
  std::ostringstream msg;
  msg << "IDA failed at t = " << tcur << " s: " << IDAGetReturnFlagName(flag);
  if (!ida.error().empty()) msg << "\n  " << ida.error();
  msg << "\n  variables with the largest weighted local error:";
  for (int k = 0; k < std::min(n, 5); ++k) {
    const int j = dae.variables()[order[k]];
    msg << "\n    " << net.variable_names()[j] << " (" << net.variable_owners(j)
        << "): weighted error " << werr[order[k]];
  }
  return msg.str();
}

}  // namespace

void InitialState(const core::Network& net, const SimulationOptions& options, std::vector<double>& y,
                  std::vector<double>& yp, SolverStats* stats) {
  const int n = net.size();
  y.assign(n, 0.0);
  yp.assign(n, 0.0);
  net.Start(y.data(), yp.data());
  if (options.init == InitMode::kSteady) {
    std::fill(yp.begin(), yp.end(), 0.0);
    const SteadyStateStats s = SolveSteadyState(net, options.t0, y);
    if (stats) stats->steady_iterations = s.iterations;
  }
}

SolverStats Simulate(const core::Network& net, const SimulationOptions& options, const OutputFn& output,
                     const ProgressFn& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!(options.t_end > options.t0)) throw core::InputError("simulation.t_end: must be after t0");
  if (!(options.output_interval > 0.0)) throw core::InputError("simulation.output_interval: must be positive");
  SolverStats stats;
  std::vector<double> y0_full, yp0_full;
  InitialState(net, options, y0_full, yp0_full, &stats);
  // A network the reduction settles completely (a source, an orifice, a tank) has
  // nothing to integrate: keep it whole so IDA has its time axis.
  std::optional<core::ReducedDae> reduced(std::in_place, net, options.t0, y0_full, options.reduce);
  if (reduced->size() == 0) reduced.emplace(net, options.t0, y0_full, false);
  const core::ReducedDae& dae = *reduced;
  const int n = dae.size();
  stats.unknowns = n;
  stats.nonzeros = dae.nnz();
  stats.eliminated = net.size() - n;
  std::vector<double> y0(n), yp0(n);
  dae.Reduce(y0_full.data(), y0.data());
  dae.Reduce(yp0_full.data(), yp0.data());
  std::vector<double> y_full(net.size()), yp_full(net.size());
  const auto emit = [&](double t, const double* yr, const double* ypr) {
    dae.Expand(t, yr, ypr, y_full.data(), yp_full.data());
    output(t, y_full.data(), yp_full.data());
  };

  SundialsWorkspace ws(dae);
  N_Vector y = ws.NewVector(), yp = ws.NewVector(), atol = ws.NewVector(), id = ws.NewVector();
  N_Vector yout = ws.NewVector(), ypout = ws.NewVector();
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y));
  std::copy(yp0.begin(), yp0.end(), N_VGetArrayPointer(yp));
  for (int j = 0; j < n; ++j) {
    N_VGetArrayPointer(atol)[j] = options.atol * dae.nominal()[j];
    N_VGetArrayPointer(id)[j] = dae.differential()[j];
  }

  Ida ida(ws);
  void* mem = ida.get();
  Check(IDAInit(mem, IdaResidual, options.t0, y, yp), "IDAInit", ida);
  Check(IDASetUserData(mem, const_cast<SundialsWorkspace*>(&ws)), "IDASetUserData", ida);
  Check(IDASVtolerances(mem, options.rtol, atol), "IDASVtolerances", ida);
  Check(IDASetLinearSolver(mem, ws.klu(), ws.matrix()), "IDASetLinearSolver", ida);
  Check(IDASetJacFn(mem, IdaJacobian), "IDASetJacFn", ida);
  Check(IDASetId(mem, id), "IDASetId", ida);
  Check(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps", ida);
  if (options.max_step > 0.0) Check(IDASetMaxStep(mem, options.max_step), "IDASetMaxStep", ida);

  const std::vector<double> breaks = net.Breakpoints(options.t0, options.t_end);
  const double dt_out = options.output_interval;
  const double t_eps = 1e-12 * std::max(1.0, std::abs(options.t_end));
  long k_out = 0;
  const auto out_time = [&](long k) { return std::min(options.t0 + k * dt_out, options.t_end); };
  const long n_out = static_cast<long>(std::floor((options.t_end - options.t0) / dt_out + 1e-9)) + 1;
  const bool end_extra = out_time(n_out - 1) < options.t_end - t_eps;  // t_end not on the grid

  const auto consistent_ic = [&](double t, double t_next) {
    // Algebraic variables and y' after a jump of the inputs, differential states kept.
    const double h = std::max(1e-9, std::min(1e-3 * (t_next - t), 1e-2 * dt_out));
    Check(IDACalcIC(mem, IDA_YA_YDP_INIT, t + h), "IDACalcIC", ida);
    Check(IDAGetConsistentIC(mem, y, yp), "IDAGetConsistentIC", ida);
  };
  // IDACalcIC leaves y' of the algebraic variables as it was; IDA's first step
  // predicts with it, and a wrong one (an input ramping from t) fails the error
  // test. It is the difference quotient of a second consistent solve a moment later.
  N_Vector y2 = ws.NewVector(), yp2 = ws.NewVector();
  const auto algebraic_derivatives = [&](double t, double t_next) {
    const double delta = std::min(1e-7 * (t_next - t), 1e-6 * dt_out);
    const double* d = N_VGetArrayPointer(id);
    double* a = N_VGetArrayPointer(y);
    double* ap = N_VGetArrayPointer(yp);
    double* b = N_VGetArrayPointer(y2);
    bool any = false;
    for (int j = 0; j < n; ++j) {
      b[j] = d[j] != 0.0 ? a[j] + delta * ap[j] : a[j];
      any |= d[j] == 0.0;
    }
    if (!any) return;
    N_VScale(1.0, yp, yp2);
    Check(IDAReInit(mem, t + delta, y2, yp2), "IDAReInit", ida);
    Check(IDACalcIC(mem, IDA_YA_YDP_INIT, t + 2.0 * delta), "IDACalcIC", ida);
    Check(IDAGetConsistentIC(mem, y2, nullptr), "IDAGetConsistentIC", ida);
    for (int j = 0; j < n; ++j) {
      if (d[j] == 0.0) ap[j] = (b[j] - a[j]) / delta;
    }
    Check(IDAReInit(mem, t, y, yp), "IDAReInit", ida);
  };

  // IDAReInit resets IDA's counters: add them up per segment.
  const auto accumulate = [&] {
    long v = 0;
    IDAGetNumSteps(mem, &v);
    stats.steps += v;
    IDAGetNumResEvals(mem, &v);
    stats.residual_evals += v;
    IDAGetNumJacEvals(mem, &v);
    stats.jacobian_evals += v;
    IDAGetNumLinSolvSetups(mem, &v);
    stats.factorizations += v;
    IDAGetNumNonlinSolvIters(mem, &v);
    stats.nonlinear_iterations += v;
    IDAGetNumErrTestFails(mem, &v);
    stats.error_test_failures += v;
    IDAGetNumNonlinSolvConvFails(mem, &v);
    stats.convergence_failures += v;
  };

  double t = options.t0;
  long tiny_steps = 0;
  std::vector<double> segment_ends;
  for (double b : breaks) {
    if (b > options.t0 + t_eps && b < options.t_end - t_eps) segment_ends.push_back(b);
  }
  segment_ends.push_back(options.t_end);
  if (options.init == InitMode::kGiven || (!breaks.empty() && std::abs(breaks.front() - options.t0) <= t_eps)) {
    consistent_ic(options.t0, segment_ends.front());
  }
  algebraic_derivatives(options.t0, segment_ends.front());
  emit(options.t0, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));
  k_out = 1;

  for (size_t s = 0; s < segment_ends.size(); ++s) {
    const double tb = segment_ends[s];
    const bool is_break = s + 1 < segment_ends.size();
    net.SetLeftLimit(is_break);
    Check(IDASetStopTime(mem, tb), "IDASetStopTime", ida);
    while (t < tb - t_eps) {
      const int flag = IDASolve(mem, tb, &t, y, yp, IDA_ONE_STEP);
      if (flag < 0) throw core::SolverError(DescribeFailure(dae, ida, ws, flag, t));
      // IDA does not fail when its step collapses to round-off without an error-test or
      // convergence failure in one step: stop rather than spin.
      double h_last = 0.0;
      IDAGetLastStep(mem, &h_last);
      tiny_steps = std::abs(h_last) < 1e-13 * std::max(1.0, std::abs(t)) ? tiny_steps + 1 : 0;
      if (tiny_steps > 1000) {
        throw core::SolverError(DescribeFailure(dae, ida, ws, 0, t) +
                                "\n  the step size collapsed to " + std::to_string(h_last) + " s");
      }
      while (k_out < n_out && out_time(k_out) <= t + t_eps) {
        const double to = std::min(out_time(k_out), t);
        Check(IDAGetDky(mem, to, 0, yout), "IDAGetDky", ida);
        Check(IDAGetDky(mem, to, 1, ypout), "IDAGetDky", ida);
        emit(to, N_VGetArrayPointer(yout), N_VGetArrayPointer(ypout));
        ++k_out;
      }
      if (progress) progress(t);
    }
    if (is_break) {
      net.SetLeftLimit(false);
      accumulate();
      Check(IDAReInit(mem, tb, y, yp), "IDAReInit", ida);
      consistent_ic(tb, segment_ends[s + 1]);
      algebraic_derivatives(tb, segment_ends[s + 1]);
      ++stats.reinitialisations;
    }
  }
  if (end_extra) emit(options.t_end, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));

  accumulate();
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats;
}

}  // namespace hydromech::solvers
