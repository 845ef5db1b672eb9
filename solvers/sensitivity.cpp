#include <klu.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/forward_sensitivities.hpp"

namespace hydromech::solvers {

namespace {

std::vector<double> ParameterScales(const SensitivityRequest& r) {
  if (r.num_parameters < 1) throw core::InputError("sensitivities: at least one parameter is needed");
  if (!r.dfdp) throw core::InputError("sensitivities: no dF/dp function given");
  if (r.scale.empty()) return std::vector<double>(r.num_parameters, 1.0);
  if (static_cast<int>(r.scale.size()) != r.num_parameters) {
    throw core::InputError("sensitivities: " + std::to_string(r.scale.size()) + " scales for " +
                           std::to_string(r.num_parameters) + " parameters");
  }
  for (size_t i = 0; i < r.scale.size(); ++i) {
    if (!(std::isfinite(r.scale[i]) && r.scale[i] > 0.0)) {
      throw core::InputError("sensitivities: the scale of parameter " + std::to_string(i) +
                             " must be positive and finite (its typical size |p|)");
    }
  }
  return r.scale;
}

}  // namespace

ForwardSensitivities::ForwardSensitivities(const SensitivityRequest& request, const SensitivityOutputFn& output,
                                           const core::ReducedDae& dae, const SundialsWorkspace& ws,
                                           const core::Discrete& discrete)
    : request_(request),
      output_(output),
      dae_(dae),
      discrete_(discrete),
      n_(dae.size()),
      ns_(request.num_parameters),
      pbar_(ParameterScales(request)) {
  // The output and dF/dp are on the network's vectors: the integrated ones must be those.
  if (dae.size() != dae.full_size()) {  // SimulateWithSensitivities turns the reduction off
    throw core::SolverError("sensitivities: internal: the integrated unknowns must be the whole network's");
  }
  N_Vector model = ws.NewVector();
  for (N_Vector** a : {&yS_, &ypS_, &yS_last_, &ypS_last_, &yS2_, &ypS2_, &yS_out_, &ypS_out_}) {
    *a = N_VCloneVectorArray(ns_, model);
    if (*a == nullptr) throw core::SolverError("cannot allocate the sensitivity vectors");
    for (int i = 0; i < ns_; ++i) N_VConst(0.0, (*a)[i]);
  }
  for (int i = 0; i < ns_; ++i) {
    out_ptrs_.push_back(N_VGetArrayPointer(yS_out_[i]));
    out_deriv_ptrs_.push_back(N_VGetArrayPointer(ypS_out_[i]));
  }
  jac_y_.assign(dae.nnz(), 0.0);
  jac_yp_.assign(dae.nnz(), 0.0);
  dfdp_.assign(static_cast<size_t>(n_) * ns_, 0.0);
  at_y_.assign(n_, 0.0);
  at_yp_.assign(n_, 0.0);
}

ForwardSensitivities::~ForwardSensitivities() {
  for (N_Vector* a : {yS_, ypS_, yS_last_, ypS_last_, yS2_, ypS2_, yS_out_, ypS_out_}) {
    if (a != nullptr) N_VDestroyVectorArray(a, ns_);
  }
}

void ForwardSensitivities::Check(int flag, const char* what) const {
  if (failure_) std::rethrow_exception(failure_);
  if (flag < 0) {
    throw core::SolverError(std::string(what) + " failed: " + OwnedFlagName(IDAGetReturnFlagName(flag)) +
                            (error_ == nullptr || error_->empty() ? "" : " (" + *error_ + ")"));
  }
}

void ForwardSensitivities::RethrowCallbackFailure() const {
  if (failure_) std::rethrow_exception(failure_);
}

void ForwardSensitivities::Start(double t0, const double* y0, const double* yp0, bool steady) {
  for (int i = 0; i < ns_; ++i) {
    N_VConst(0.0, yS_[i]);
    N_VConst(0.0, ypS_[i]);
  }
  if (steady) SteadySensitivities(t0, y0, yp0);
}

// The steady state y0(p) solves F(t0, y0, y0', p) = 0 with y0' fixed (zero, or the start
// velocities of a steady motion): F_y dy0/dp = -dF/dp, one KLU factorisation of F_y.
void ForwardSensitivities::SteadySensitivities(double t0, const double* y0, const double* yp0) {
  Linearise(t0, y0, yp0);
  std::vector<Index> Ap(dae_.col_ptr()), Ai(dae_.row_index());
  klu_l_common common;
  klu_l_defaults(&common);
  klu_l_symbolic* symbolic = klu_l_analyze(n_, Ap.data(), Ai.data(), &common);
  klu_l_numeric* numeric =
      symbolic != nullptr ? klu_l_factor(Ap.data(), Ai.data(), jac_y_.data(), symbolic, &common) : nullptr;
  bool singular = numeric == nullptr || common.status == KLU_SINGULAR;
  const long singular_col = singular ? common.singular_col : -1;
  std::vector<double> x(dfdp_.size());
  for (size_t k = 0; k < x.size(); ++k) x[k] = -dfdp_[k];
  if (!singular) klu_l_solve(symbolic, numeric, n_, ns_, x.data(), &common);
  if (numeric != nullptr) klu_l_free_numeric(&numeric, &common);
  if (symbolic != nullptr) klu_l_free_symbolic(&symbolic, &common);
  for (double v : x) singular |= !std::isfinite(v);
  if (singular) {
    std::ostringstream msg;
    msg << "sensitivities: the steady initial state's sensitivities need a nonsingular dF/dy at t0 = " << t0
        << " s (a steady state that is not isolated: a position nothing holds, a closed volume)";
    if (singular_col >= 0 && singular_col < n_) {
      msg << "; first singular column: " << dae_.network().variable_names()[dae_.variables()[singular_col]];
    }
    msg << "; use \"init\": \"given\" with start values";
    throw core::SolverError(msg.str());
  }
  for (int i = 0; i < ns_; ++i) {
    std::copy(x.begin() + static_cast<long>(i) * n_, x.begin() + static_cast<long>(i + 1) * n_,
              N_VGetArrayPointer(yS_[i]));
  }
}

void ForwardSensitivities::Attach(void* mem, const std::string* error) {
  mem_ = mem;
  error_ = error;
  Check(IDASensInit(mem, ns_, IDA_STAGGERED, &ForwardSensitivities::Residual, yS_, ypS_), "IDASensInit");
  Check(IDASensEEtolerances(mem), "IDASensEEtolerances");
  Check(IDASetSensParams(mem, nullptr, pbar_.data(), nullptr), "IDASetSensParams");
  Check(IDASetSensErrCon(mem, request_.error_control ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
}

void ForwardSensitivities::ReInit() { ReInitFrom(yS_, ypS_); }

// IDASensReInit puts pbar back to 1: the scales (and, to be sure, the error test's choice) are
// set again every time.
void ForwardSensitivities::ReInitFrom(N_Vector* yS, N_Vector* ypS) {
  Check(IDASensReInit(mem_, IDA_STAGGERED, yS, ypS), "IDASensReInit");
  Check(IDASetSensParams(mem_, nullptr, pbar_.data(), nullptr), "IDASetSensParams");
  Check(IDASetSensErrCon(mem_, request_.error_control ? SUNTRUE : SUNFALSE), "IDASetSensErrCon");
}

void ForwardSensitivities::TakeConsistent() {
  Check(IDAGetSensConsistentIC(mem_, yS_, ypS_), "IDAGetSensConsistentIC");
}

void ForwardSensitivities::TakeAt(double t) {
  Check(IDAGetSensDky(mem_, t, 0, yS_), "IDAGetSensDky");
  Check(IDAGetSensDky(mem_, t, 1, ypS_), "IDAGetSensDky");
}

void ForwardSensitivities::ReInitAhead(double delta, const double* id) {
  for (int i = 0; i < ns_; ++i) {
    const double* s = N_VGetArrayPointer(yS_[i]);
    const double* sp = N_VGetArrayPointer(ypS_[i]);
    double* s2 = N_VGetArrayPointer(yS2_[i]);
    for (int j = 0; j < n_; ++j) s2[j] = id[j] != 0.0 ? s[j] + delta * sp[j] : s[j];
    N_VScale(1.0, ypS_[i], ypS2_[i]);
  }
  ReInitFrom(yS2_, ypS2_);
}

void ForwardSensitivities::AlgebraicDerivatives(double delta, const double* id) {
  Check(IDAGetSensConsistentIC(mem_, yS2_, nullptr), "IDAGetSensConsistentIC");
  for (int i = 0; i < ns_; ++i) {
    const double* s = N_VGetArrayPointer(yS_[i]);
    const double* s2 = N_VGetArrayPointer(yS2_[i]);
    double* sp = N_VGetArrayPointer(ypS_[i]);
    for (int j = 0; j < n_; ++j) {
      if (id[j] == 0.0) sp[j] = (s2[j] - s[j]) / delta;
    }
  }
}

void ForwardSensitivities::Snapshot() {
  for (int i = 0; i < ns_; ++i) {
    N_VScale(1.0, yS_[i], yS_last_[i]);
    N_VScale(1.0, ypS_[i], ypS_last_[i]);
  }
}

void ForwardSensitivities::Restore() {
  for (int i = 0; i < ns_; ++i) {
    N_VScale(1.0, yS_last_[i], yS_[i]);
    N_VScale(1.0, ypS_last_[i], ypS_[i]);
  }
}

void ForwardSensitivities::Emit(double t, bool interpolate, const double* y, const double* yp) {
  if (interpolate) {
    Check(IDAGetSensDky(mem_, t, 0, yS_out_), "IDAGetSensDky");
    Check(IDAGetSensDky(mem_, t, 1, ypS_out_), "IDAGetSensDky");
  } else {
    for (int i = 0; i < ns_; ++i) {
      N_VScale(1.0, yS_[i], yS_out_[i]);
      N_VScale(1.0, ypS_[i], ypS_out_[i]);
    }
  }
  output_(t, y, yp, discrete_, out_ptrs_.data(), out_deriv_ptrs_.data());
}

long ForwardSensitivities::ResidualEvals() const {
  long v = 0;
  IDAGetSensNumResEvals(mem_, &v);
  return v;
}

// F_y, F_y' and dF/dp at (t, y, y') and the held modes, kept for the calls that follow at the
// same point: the staggered corrector's iterations and the consistent initial sensitivities
// evaluate at one converged state (and dF/dp costs the caller two residuals per parameter).
void ForwardSensitivities::Linearise(double t, const double* y, const double* yp) {
  dae_.Jacobian(t, y, yp, 1.0, 0.0, jac_y_.data(), &discrete_);
  dae_.Jacobian(t, y, yp, 0.0, 1.0, jac_yp_.data(), &discrete_);
  for (int i = 0; i < ns_; ++i) request_.dfdp(i, t, y, yp, discrete_, dfdp_.data() + static_cast<size_t>(i) * n_);
  at_t_ = t;
  std::copy(y, y + n_, at_y_.begin());
  std::copy(yp, yp + n_, at_yp_.begin());
  at_modes_ = discrete_.modes;  // the size is fixed: no allocation after the first call
  at_left_limit_ = discrete_.LeftLimit(t);
  at_valid_ = true;
}

// Bit for bit (a released mode is NaN).
bool ForwardSensitivities::Cached(double t, const double* y, const double* yp) const {
  const auto same = [](const double* a, const double* b, size_t n) {
    return std::memcmp(a, b, n * sizeof(double)) == 0;
  };
  return at_valid_ && same(&t, &at_t_, 1) && at_left_limit_ == discrete_.LeftLimit(t) && same(y, at_y_.data(), n_) &&
         same(yp, at_yp_.data(), n_) && at_modes_.size() == discrete_.modes.size() &&
         same(discrete_.modes.data(), at_modes_.data(), at_modes_.size());
}

// r += J x with J's values on the pattern (CSC).
void ForwardSensitivities::MultiplyAdd(const std::vector<double>& values, const double* x, double* r) const {
  const std::vector<Index>& cp = dae_.col_ptr();
  const std::vector<Index>& ri = dae_.row_index();
  for (int j = 0; j < n_; ++j) {
    const double xj = x[j];
    if (xj == 0.0) continue;
    for (Index k = cp[j]; k < cp[j + 1]; ++k) r[ri[k]] += values[k] * xj;
  }
}

int ForwardSensitivities::Residual(int, double t, N_Vector yy, N_Vector yp, N_Vector, N_Vector* yS, N_Vector* ypS,
                                   N_Vector* resS, void* user, N_Vector, N_Vector, N_Vector) {
  ForwardSensitivities& self = *static_cast<IdaUserData*>(user)->sensitivities;
  const double* y = N_VGetArrayPointer(yy);
  const double* p = N_VGetArrayPointer(yp);
  try {  // the caller's dF/dp may throw: not through IDAS's C frames
    if (!self.Cached(t, y, p)) self.Linearise(t, y, p);
  } catch (...) {
    self.failure_ = std::current_exception();
    return -1;
  }
  const int n = self.n_;
  for (int i = 0; i < self.ns_; ++i) {
    double* r = N_VGetArrayPointer(resS[i]);
    std::copy(self.dfdp_.begin() + static_cast<long>(i) * n, self.dfdp_.begin() + static_cast<long>(i + 1) * n, r);
    self.MultiplyAdd(self.jac_y_, N_VGetArrayPointer(yS[i]), r);
    self.MultiplyAdd(self.jac_yp_, N_VGetArrayPointer(ypS[i]), r);
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(r[j])) return 1;  // recoverable: IDAS retries with a smaller step
    }
  }
  return 0;
}

}  // namespace hydromech::solvers
