#pragma once
// The one place SUNDIALS types appear: RAII owners for the context, vectors,
// the CSC matrix and the KLU solver, and the copy of the network's pattern
// into a matrix that IDA/KINSOL zeroed (pattern included) before a Jacobian call.
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/network.hpp"
#include "core/reduction.hpp"

namespace hydromech::solvers {

class SundialsWorkspace {
 public:
  explicit SundialsWorkspace(const core::Network& net);
  /// For the integrator: the reduced DAE (constants and dangling unknowns removed).
  explicit SundialsWorkspace(const core::ReducedDae& dae);
  ~SundialsWorkspace();
  SundialsWorkspace(const SundialsWorkspace&) = delete;
  SundialsWorkspace& operator=(const SundialsWorkspace&) = delete;

  SUNContext context() const { return ctx_; }
  N_Vector NewVector() const;  // owned by the workspace
  SUNMatrix matrix() const { return matrix_; }
  SUNLinearSolver klu() const { return klu_; }
  /// Writes alpha dF/dy + beta dF/dy' into J, restoring the pattern first.
  void FillJacobian(SUNMatrix J, double t, const double* y, const double* yp, double alpha, double beta) const;
  void Residual(double t, const double* y, const double* yp, double* f) const;
  /// Guards of the held modes (the transient's root finding), at the frozen time if set.
  void Guards(double t, const double* y, const double* yp, double* g) const;
  /// The discrete state (held modes, left limit) residuals, Jacobians and guards are
  /// evaluated with; owned by the caller (the transient solver), nullptr: free.
  void SetDiscrete(const core::Discrete* d) { discrete_ = d; }
  /// Evaluate every function at this time whatever t the integrator asks for (the
  /// inputs frozen: pseudo-transient continuation of the steady state). NaN: off.
  void SetFrozenTime(double t) { frozen_t_ = t; }
  int size() const { return dae_ ? dae_->size() : net_.size(); }
  const core::Network& network() const { return net_; }

 private:
  void Allocate(sunindextype n, sunindextype nnz);
  const core::Network& net_;
  const core::ReducedDae* dae_ = nullptr;
  const core::Discrete* discrete_ = nullptr;
  double frozen_t_ = std::numeric_limits<double>::quiet_NaN();
  double Time(double t) const { return std::isnan(frozen_t_) ? t : frozen_t_; }
  SUNContext ctx_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver klu_ = nullptr;
  N_Vector template_ = nullptr;
  mutable std::vector<N_Vector> vectors_;
};

/// KINSOL's exact Newton (the Jacobian refactored every iteration) with a line search on the
/// workspace's matrix and KLU, to a scaled residual of 1e-11: the steady state and the
/// consistent initialisation's fallback. `f` and `jac` are KINSOL's callbacks with `data`.
struct ExactNewtonRun {
  bool converged = false;  // KINSol succeeded, or its line search stalled within round-off
  int flag = 0;            // KINSol's
  long iterations = 0, residual_evals = 0;
  double residual_norm = 0.0;  // KINSOL's scaled norm at the end
  std::string error;           // KINSOL's message on failure
};
struct ExactNewtonSettings {
  long max_iterations = 500;
  double max_step = 0.0;  // scaled; 0: KINSOL's default (1000 times the scaled start vector)
};
ExactNewtonRun SolveExactNewton(const SundialsWorkspace& ws, KINSysFn f, KINLsJacFn jac, void* data, N_Vector u,
                                N_Vector uscale, N_Vector fscale, const ExactNewtonSettings& settings);

/// Collects SUNDIALS error messages so that failures are reported by our own
/// exception rather than printed to stderr.
/// The name of a SUNDIALS return flag, from the module's *GetReturnFlagName (which returns
/// a string the caller must free): OwnedFlagName(IDAGetReturnFlagName(flag)).
std::string OwnedFlagName(char* name);

void CaptureSundialsError(int error_code, const char* module, const char* function, char* msg, void* user_data);

}  // namespace hydromech::solvers
