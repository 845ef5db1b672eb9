#include "solvers/sundials_adapter.hpp"

#include <klu.h>
#include <sunlinsol/sunlinsol_klu.h>

#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstdlib>

#include <algorithm>

#include "core/errors.hpp"

namespace hydromech::solvers {

namespace {
constexpr double kKluInitialMemory = 1.2;  // times nnz(A), for each of L and U (KLU's default: 10)
constexpr double kRoundOffNorm = 1e-6;      // scaled norm of F accepted after a stalled line search (ExactNewtonRun)

// SUNDIALS' KLU forgets its symbolic analysis at every (re)initialisation of the integrator
// (each breakpoint and event, twice at a run's start) and analyses the pattern again, which
// costs as much as a factorisation and needs the ordering's workspace. The
// pattern is the network's, fixed for the workspace's life, so the analysis stands: only the
// numeric factorisation starts afresh (new pivots, as before: the same factors bit for bit).
int SetupKeepingAnalysis(SUNLinearSolver s, SUNMatrix a) {
  auto* c = static_cast<SUNLinearSolverContent_KLU>(s->content);
  if (!c->first_factorize || c->symbolic == nullptr) return SUNLinSolSetup_KLU(s, a);
  if (c->numeric != nullptr) klu_l_free_numeric(&c->numeric, &c->common);
  c->numeric = klu_l_factor(SUNSparseMatrix_IndexPointers(a), SUNSparseMatrix_IndexValues(a), SUNSparseMatrix_Data(a),
                            c->symbolic, &c->common);
  c->first_factorize = c->numeric == nullptr;
  c->last_flag = c->numeric == nullptr ? SUNLS_PACKAGE_FAIL_UNREC : SUNLS_SUCCESS;
  return c->last_flag;
}

// The weighted RMS norm, IDA's most frequent vector operation (the Newton test, the error
// test and the order selection: about ten per step). SUNDIALS' serial version sums in one
// chain, so each term waits for the previous addition (four cycles): 24 % of the mine-hoist
// plant's run at 263 unknowns. Four partial sums run side by side; the result differs from
// the single chain's only in rounding.
sunrealtype WrmsNorm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* wd = NV_DATA_S(w);
  sunrealtype s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  sunindextype i = 0;
  for (; i + 4 <= n; i += 4) {
    const sunrealtype a = xd[i] * wd[i], b = xd[i + 1] * wd[i + 1];
    const sunrealtype c = xd[i + 2] * wd[i + 2], d = xd[i + 3] * wd[i + 3];
    s0 += a * a;
    s1 += b * b;
    s2 += c * c;
    s3 += d * d;
  }
  for (; i < n; ++i) s0 += (xd[i] * wd[i]) * (xd[i] * wd[i]);
  return std::sqrt(((s0 + s1) + (s2 + s3)) / static_cast<sunrealtype>(n));
}

// IDA's other frequent vector operations (the predictor's linear combination, the Newton
// update, the corrections of phi), as one branch-free loop each. SUNDIALS' serial versions
// dispatch among a dozen special cases to a helper per case, which at a few to a few hundred
// unknowns costs more than the arithmetic. The results are SUNDIALS' bit for bit: the special
// cases differ from a x + b y only where SUNDIALS writes a (x + y) or a (x - y), kept here, and
// in multiplications by 1 or -1, which are exact. The predictor sums in SUNDIALS' order.
void LinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void Scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  sunrealtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

int LinearCombination(int nvec, sunrealtype* c, N_Vector* x, N_Vector z) {
  if (nvec == 1) return Scale(c[0], x[0], z), 0;
  if (nvec == 2) return LinearSum(c[0], x[0], c[1], x[1], z), 0;
  constexpr int kMaxTerms = 8;  // IDA's predictor: order + 1 <= 6 terms
  if (nvec > kMaxTerms) return N_VLinearCombination_Serial(nvec, c, x, z);
  const sunindextype n = NV_LENGTH_S(z);
  const sunrealtype* xd[kMaxTerms];
  for (int k = 0; k < nvec; ++k) xd[k] = NV_DATA_S(x[k]);
  sunrealtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) {
    sunrealtype sum = c[0] * xd[0][i];
    for (int k = 1; k < nvec; ++k) sum += c[k] * xd[k][i];
    zd[i] = sum;
  }
  return 0;
}

int LinearSumVectorArray(int nvec, sunrealtype a, N_Vector* x, sunrealtype b, N_Vector* y, N_Vector* z) {
  for (int k = 0; k < nvec; ++k) LinearSum(a, x[k], b, y[k], z[k]);
  return 0;
}

int ScaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  for (int k = 0; k < nvec; ++k) {
    const sunrealtype* yd = NV_DATA_S(y[k]);
    sunrealtype* zd = NV_DATA_S(z[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}
}  // namespace

SundialsWorkspace::SundialsWorkspace(const core::Network& net) : net_(net) { Allocate(net.size(), net.nnz()); }

SundialsWorkspace::SundialsWorkspace(const core::ReducedDae& dae) : net_(dae.network()), dae_(&dae) {
  Allocate(dae.size(), dae.nnz());
}

void SundialsWorkspace::Allocate(sunindextype n, sunindextype nnz) {
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw core::SolverError("cannot create a SUNDIALS context");
  template_ = N_VNew_Serial(n, ctx_);
  if (template_ != nullptr) {
    N_VEnableFusedOps_Serial(template_, SUNTRUE);
    template_->ops->nvwrmsnorm = WrmsNorm;  // the clones IDA and KINSOL make share the table's entries
    template_->ops->nvlinearsum = LinearSum;
    template_->ops->nvscale = Scale;
    template_->ops->nvlinearcombination = LinearCombination;
    template_->ops->nvlinearsumvectorarray = LinearSumVectorArray;
    template_->ops->nvscaleaddmulti = ScaleAddMulti;
  }
  matrix_ = SUNSparseMatrix(n, n, std::max<sunindextype>(nnz, 1), CSC_MAT, ctx_);
  klu_ = SUNLinSol_KLU(template_, matrix_, ctx_);
  if (template_ == nullptr || matrix_ == nullptr || klu_ == nullptr) {
    throw core::SolverError("cannot allocate the sparse matrix and KLU solver");
  }
  // AMD on the pattern of A + A' (KLU's own default; SUNDIALS chooses COLAMD): a network's
  // Jacobian is structurally almost symmetric, each connection coupling both ways. At 1e5
  // unknowns it analyses faster, needs no COLAMD workspace (6 MB less) and its factors solve
  // about 5 % faster; the mine-hoist plant runs 4 % faster.
  SUNLinSol_KLUSetOrdering(klu_, 0);
  // KLU reserves initmem (10) nnz(A) + n entries for each of L and U before the first
  // factorisation: 1 KB per unknown on a network's sparse pattern, mostly never used. It
  // grows the arrays when a factorisation needs more (the factors do not change), so start
  // from about what a network's pattern fills.
  SUNLinSol_KLUGetCommon(klu_)->initmem = kKluInitialMemory;
  klu_->ops->setup = SetupKeepingAnalysis;
}

SundialsWorkspace::~SundialsWorkspace() {
  for (N_Vector v : vectors_) N_VDestroy(v);
  if (klu_) SUNLinSolFree(klu_);
  if (matrix_) SUNMatDestroy(matrix_);
  if (template_) N_VDestroy(template_);
  if (ctx_) SUNContext_Free(&ctx_);
}

N_Vector SundialsWorkspace::NewVector() const {
  vectors_.push_back(N_VClone(template_));
  N_VConst(0.0, vectors_.back());
  return vectors_.back();
}

void SundialsWorkspace::FillJacobian(SUNMatrix J, double t, const double* y, const double* yp, double alpha,
                                     double beta) const {
  const auto& cp = dae_ ? dae_->col_ptr() : net_.col_ptr();
  const auto& ri = dae_ ? dae_->row_index() : net_.row_index();
  std::copy(cp.begin(), cp.end(), SUNSparseMatrix_IndexPointers(J));
  std::copy(ri.begin(), ri.end(), SUNSparseMatrix_IndexValues(J));
  if (dae_) {
    dae_->Jacobian(Time(t), y, yp, alpha, beta, SUNSparseMatrix_Data(J), discrete_);
  } else {
    net_.Jacobian(Time(t), y, yp, alpha, beta, SUNSparseMatrix_Data(J), discrete_);
  }
}

void SundialsWorkspace::Residual(double t, const double* y, const double* yp, double* f) const {
  if (dae_) {
    dae_->Residual(Time(t), y, yp, f, discrete_);
  } else {
    net_.Residual(Time(t), y, yp, f, discrete_);
  }
}

void SundialsWorkspace::Guards(double t, const double* y, const double* yp, double* g) const {
  static const core::Discrete kFree;
  const core::Discrete& d = discrete_ != nullptr ? *discrete_ : kFree;
  if (dae_) {
    dae_->Guards(Time(t), y, yp, d, g);
  } else {
    net_.Guards(Time(t), y, yp, d, g);
  }
}

ExactNewtonRun SolveExactNewton(const SundialsWorkspace& ws, KINSysFn f, KINLsJacFn jac, void* data, N_Vector u,
                                N_Vector uscale, N_Vector fscale, const ExactNewtonSettings& settings) {
  void* kin = KINCreate(ws.context());
  if (kin == nullptr) throw core::SolverError("cannot create KINSOL");
  ExactNewtonRun run;
  KINSetErrHandlerFn(kin, CaptureSundialsError, &run.error);
  KINInit(kin, f, u);
  KINSetUserData(kin, data);
  KINSetLinearSolver(kin, ws.klu(), ws.matrix());
  KINSetJacFn(kin, jac);
  KINSetFuncNormTol(kin, 1e-11);
  KINSetScaledStepTol(kin, 1e-13);
  KINSetNumMaxIters(kin, settings.max_iterations);
  KINSetMaxSetupCalls(kin, 1);  // exact Newton: refactor every iteration
  if (settings.max_step > 0.0) KINSetMaxNewtonStep(kin, settings.max_step);
  run.flag = KINSol(kin, u, KIN_LINESEARCH, uscale, fscale);
  KINGetNumNonlinSolvIters(kin, &run.iterations);
  KINGetNumFuncEvals(kin, &run.residual_evals);
  KINGetFuncNorm(kin, &run.residual_norm);
  KINFree(&kin);
  // A line search that cannot improve on a point already within round-off of the solution
  // is a solution (IDA's consistent initialisation polishes it): the flows into a node
  // between nearly closed valves sum to ~1e-20 m^3/s of round-off, which the row scale
  // (1 / the largest dq/dp times the pressure nominal) makes ~1e-8, above the 1e-11 asked.
  run.converged = run.flag >= 0 || (run.flag == KIN_LINESEARCH_NONCONV && run.residual_norm <= kRoundOffNorm);
  return run;
}

void CaptureSundialsError(int error_code, const char* module, const char* function, char* msg, void* user_data) {
  auto* out = static_cast<std::string*>(user_data);
  if (out == nullptr) return;
  *out = std::string(module) + "::" + function + " (" + std::to_string(error_code) + "): " + msg;
}

std::string OwnedFlagName(char* name) {
  std::string s = name != nullptr ? name : "?";
  free(name);
  return s;
}

}  // namespace hydromech::solvers
