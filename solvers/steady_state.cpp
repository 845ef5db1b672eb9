#include "solvers/steady_state.hpp"

#include <kinsol/kinsol.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

namespace {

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
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(u));
  const std::vector<double> rows = RowScales(net, t, y, data.yp);
  for (int j = 0; j < n; ++j) {
    N_VGetArrayPointer(uscale)[j] = 1.0 / net.nominal()[j];
    N_VGetArrayPointer(fscale)[j] = rows[j];
  }
  void* kin = KINCreate(ws.context());
  std::string sundials_error;
  KINSetErrHandlerFn(kin, CaptureSundialsError, &sundials_error);
  KINInit(kin, KinResidual, u);
  KINSetUserData(kin, &data);
  KINSetLinearSolver(kin, ws.klu(), ws.matrix());
  KINSetJacFn(kin, KinJacobian);
  KINSetFuncNormTol(kin, 1e-11);
  KINSetScaledStepTol(kin, 1e-13);
  KINSetNumMaxIters(kin, 500);
  KINSetMaxSetupCalls(kin, 1);  // exact Newton: refactor every iteration
  // The default cap on a Newton step (1000 times the scaled start vector) can stall a
  // start from mostly zero values (KIN_MXNEWT_5X_EXCEEDED): then the line search guards alone.
  if (options.long_steps) KINSetMaxNewtonStep(kin, 1e12);
  const int flag = KINSol(kin, u, KIN_LINESEARCH, uscale, fscale);
  SteadyStateStats stats;
  long v = 0;
  KINGetNumNonlinSolvIters(kin, &v);
  stats.iterations = v;
  KINGetNumFuncEvals(kin, &v);
  stats.residual_evals = v;
  KINGetFuncNorm(kin, &stats.residual_norm);
  std::copy(N_VGetArrayPointer(u), N_VGetArrayPointer(u) + n, y.begin());
  KINFree(&kin);
  if (flag < 0) {
    std::vector<double> f(n);
    net.Residual(t, y.data(), data.yp.data(), f.data(), modes);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return std::abs(f[a] * rows[a]) > std::abs(f[b] * rows[b]); });
    std::ostringstream msg;
    msg << "steady-state initialisation at t = " << t << " s failed (" << OwnedFlagName(KINGetReturnFlagName(flag)) << ")";
    if (!sundials_error.empty()) msg << ": " << sundials_error;
    msg << "\n  largest scaled residuals:";
    std::string advice;
    for (int k = 0; k < std::min(n, 5); ++k) {
      msg << "\n    " << net.equation_names()[order[k]] << " = " << f[order[k]];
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
