#include "solvers/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

namespace {

constexpr int kMaxSignalSweeps = 32;  // deeper than any block chain settles at one instant

struct SteadyData {
  const SundialsWorkspace* ws;
  double t;
  std::vector<double> yp;  // y'_0: zero, or the start velocities of a steady motion
  const core::Discrete* modes;
};

int KinResidual(N_Vector u, N_Vector f, void* user) {
  auto* d = static_cast<SteadyData*>(user);
  d->ws->network().Residual(d->t, N_VGetArrayPointer(u), d->yp.data(), N_VGetArrayPointer(f), d->modes);
  for (sunindextype i = 0, n = N_VGetLength(f); i < n; ++i) {
    if (!std::isfinite(N_VGetArrayPointer(f)[i])) return 1;  // recoverable: line search backs off
  }
  return 0;
}

int KinJacobian(N_Vector u, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector) {
  auto* d = static_cast<SteadyData*>(user);
  d->ws->FillJacobian(J, d->t, N_VGetArrayPointer(u), d->yp.data(), 1.0, 0.0);
  return 0;
}

// Row scales: each equation divided by the largest |dF_r/dy_j| * nominal_j, so
// a flow balance in m^3/s and a force balance in N weigh alike.
std::vector<double> RowScales(const core::Network& net, double t, const std::vector<double>& y,
                              const std::vector<double>& yp) {
  const int n = net.size();
  std::vector<double> vals(net.nnz()), scale(n, 0.0);
  net.Jacobian(t, y.data(), yp.data(), 1.0, 0.0, vals.data());
  for (int j = 0; j < n; ++j) {
    for (auto k = net.col_ptr()[j]; k < net.col_ptr()[j + 1]; ++k) {
      const auto r = net.row_index()[k];
      scale[r] = std::max(scale[r], std::abs(vals[k]) * net.nominal()[j]);
    }
  }
  for (double& s : scale) s = (s > 0.0 && std::isfinite(s)) ? 1.0 / s : 1.0;
  return scale;
}

// The signal outputs made consistent with the start guess before Newton: each output
// equation solved for its own output (y_j -= r_j / (dr_j/dy_j)), sweep after sweep, so a
// chain of blocks passes its start values through (a drive's torque gated by Not(estop)
// would otherwise start as 0 * torque, and Newton's first Jacobian would miss the torque).
void PropagateSignals(const core::Network& net, double t, std::vector<double>& y, const std::vector<double>& yp,
                      const core::Discrete* modes) {
  const std::vector<int>& nodes = net.signal_nodes();
  if (nodes.empty()) return;
  const int n = net.size();
  std::vector<double> vals(net.nnz()), diag(n, 0.0), f(n);
  net.Jacobian(t, y.data(), yp.data(), 1.0, 0.0, vals.data(), modes);
  for (int j : nodes) {
    for (auto k = net.col_ptr()[j]; k < net.col_ptr()[j + 1]; ++k) {
      if (net.row_index()[k] == j) diag[j] = vals[k];
    }
  }
  for (int sweep = 0; sweep < kMaxSignalSweeps; ++sweep) {
    net.Residual(t, y.data(), yp.data(), f.data(), modes);
    bool moved = false;
    for (int j : nodes) {
      if (diag[j] == 0.0 || !std::isfinite(f[j])) continue;
      const double step = f[j] / diag[j];
      moved |= std::abs(step) > 1e-12 * (std::abs(y[j]) + net.nominal()[j]);
      y[j] -= step;
    }
    if (!moved) return;
  }
}

}  // namespace

SteadyStateStats SolveSteadyState(const core::Network& net, double t, std::vector<double>& y,
                                  const SteadyStateOptions& options) {
  const core::Discrete* modes = options.modes;
  const int n = net.size();
  SundialsWorkspace ws(net);
  ws.SetDiscrete(modes);
  SteadyData data{&ws, t, options.yp ? *options.yp : std::vector<double>(n, 0.0), modes};
  N_Vector u = ws.NewVector();
  N_Vector uscale = ws.NewVector();
  N_Vector fscale = ws.NewVector();
  PropagateSignals(net, t, y, data.yp, modes);
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(u));
  const std::vector<double> rows = RowScales(net, t, y, data.yp);
  for (int j = 0; j < n; ++j) {
    N_VGetArrayPointer(uscale)[j] = 1.0 / net.nominal()[j];
    N_VGetArrayPointer(fscale)[j] = rows[j];
  }
  // The default cap on a Newton step (1000 times the scaled start vector) can stall a
  // start from mostly zero values (KIN_MXNEWT_5X_EXCEEDED): then the line search guards alone.
  ExactNewtonSettings settings;
  if (options.long_steps) settings.max_step = 1e12;
  const ExactNewtonRun run = SolveExactNewton(ws, KinResidual, KinJacobian, &data, u, uscale, fscale, settings);
  const int flag = run.flag;
  const std::string& sundials_error = run.error;
  SteadyStateStats stats{run.iterations, run.residual_evals, run.residual_norm};
  std::copy(N_VGetArrayPointer(u), N_VGetArrayPointer(u) + n, y.begin());
  if (!run.converged) {
    std::vector<double> f(n);
    net.Residual(t, y.data(), data.yp.data(), f.data(), modes);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::abs(f[a] * rows[a]) > std::abs(f[b] * rows[b]); });
    std::ostringstream msg;
    msg << "steady-state initialisation at t = " << t << " s failed (" << OwnedFlagName(KINGetReturnFlagName(flag)) << ")";
    if (!sundials_error.empty()) msg << ": " << sundials_error;
    msg << "\n  scaled residual norm " << stats.residual_norm << " after " << stats.iterations << " iterations";
    msg << "\n  largest scaled residuals:";
    std::string advice;
    for (int k = 0; k < std::min(n, 5); ++k) {
      msg << "\n    " << net.equation_name(order[k]) << " = " << f[order[k]];
      for (const std::string& p : net.StartValueParameters(order[k])) {
        if (advice.find(p) == std::string::npos) advice += (advice.empty() ? "" : ", ") + p;
      }
    }
    if (!advice.empty()) msg << "\n  give a start guess near the operating point: " << advice;
    msg << "\n  or try \"init\": \"given\" with start values, or check that a steady state exists for the inputs at t0";
    throw core::SolverError(msg.str());
  }
  return stats;
}

}  // namespace hydromech::solvers
