#pragma once
// The sensitivity side of a transient run (TransientRun in solvers/transient.cpp; the public
// interface is solvers/sensitivity.hpp): IDAS's forward sensitivities attached to the run's
// IDAS memory, their current values kept beside the run's y, y' (what every IDAReInit restarts
// from), the sensitivity residual and the output. Internal to the solvers library.
#include <idas/idas.h>

#include <exception>
#include <string>
#include <vector>

#include "core/reduction.hpp"
#include "solvers/sensitivity.hpp"
#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

class ForwardSensitivities;

/// IDAS's user data for every callback of a run: the residual's workspace and, in a
/// sensitivity run, the sensitivities (nullptr otherwise).
struct IdaUserData {
  const SundialsWorkspace* workspace = nullptr;
  ForwardSensitivities* sensitivities = nullptr;
  double rtol = 0.0;              // the error weights' (a plain run's IdaErrorWeights)
  const double* atol = nullptr;   // per unknown
};

class ForwardSensitivities {
 public:
  /// Checks the request (core::InputError); `dae` must be the whole network (no reduction) and
  /// `discrete` the held modes the run's residual is evaluated with.
  ForwardSensitivities(const SensitivityRequest& request, const SensitivityOutputFn& output,
                       const core::ReducedDae& dae, const SundialsWorkspace& ws, const core::Discrete& discrete);
  ~ForwardSensitivities();
  ForwardSensitivities(const ForwardSensitivities&) = delete;
  ForwardSensitivities& operator=(const ForwardSensitivities&) = delete;

  /// The initial sensitivities at (t0, y0, y0'): steady: s = -F_y^-1 dF/dp, s' = 0 (SolverError
  /// when F_y is singular there); given: 0 (IDACalcIC makes the algebraic ones consistent).
  void Start(double t0, const double* y0, const double* yp0, bool steady);
  /// IDASensInit and the sensitivity options, after IDAInit; `error`: the run's captured IDAS message.
  void Attach(void* mem, const std::string* error);
  /// IDASensReInit with the current values: after every IDAReInit at the run's y, y'.
  void ReInit();
  /// The current values from IDACalcIC's consistent ones (with IDAGetConsistentIC).
  void TakeConsistent();
  /// The current values from IDAS's interpolant at t (after a step, at an event's root).
  void TakeAt(double t);
  /// The run's second consistent solve a moment later (TransientRun::AlgebraicDerivatives):
  /// IDASensReInit with s + delta s' for the differential unknowns (id != 0) ...
  void ReInitAhead(double delta, const double* id);
  /// ... and after its IDACalcIC, s' of the algebraic unknowns from the two solves' difference
  /// quotient, the same as y' (a wrong s' fails the first step's error test).
  void AlgebraicDerivatives(double delta, const double* id);
  /// The current values kept at an accepted step / put back (TransientRun::Recover).
  void Snapshot();
  void Restore();
  /// The output at t with the run's full y, y': interpolated by IDAS (an output time within the
  /// last step) or the current values.
  void Emit(double t, bool interpolate, const double* y, const double* yp);
  /// IDAS's sensitivity residual evaluations since the last IDASensReInit.
  long ResidualEvals() const;
  /// What the caller's dF/dp threw inside IDAS (the residual returned -1): thrown again here.
  void RethrowCallbackFailure() const;

  /// IDASensResFn: resS_i = F_y yS_i + F_y' ypS_i + dF/dp_i.
  static int Residual(int ns, double t, N_Vector yy, N_Vector yp, N_Vector res, N_Vector* yS, N_Vector* ypS,
                      N_Vector* resS, void* user, N_Vector, N_Vector, N_Vector);

 private:
  using Index = core::Network::Index;
  void Check(int flag, const char* what) const;
  void ReInitFrom(N_Vector* yS, N_Vector* ypS);
  void Linearise(double t, const double* y, const double* yp);
  bool Cached(double t, const double* y, const double* yp) const;
  void MultiplyAdd(const std::vector<double>& values, const double* x, double* r) const;
  void SteadySensitivities(double t0, const double* y0, const double* yp0);

  const SensitivityRequest& request_;
  const SensitivityOutputFn& output_;
  const core::ReducedDae& dae_;
  const core::Discrete& discrete_;
  const int n_, ns_;
  std::vector<double> pbar_;
  void* mem_ = nullptr;
  const std::string* error_ = nullptr;
  // Current (consistent with the run's y_, yp_), last accepted, shifted (AlgebraicDerivatives)
  // and output values; N_VCloneVectorArray of the workspace's vectors.
  N_Vector *yS_ = nullptr, *ypS_ = nullptr, *yS_last_ = nullptr, *ypS_last_ = nullptr;
  N_Vector *yS2_ = nullptr, *ypS2_ = nullptr, *yS_out_ = nullptr, *ypS_out_ = nullptr;
  std::vector<const double*> out_ptrs_, out_deriv_ptrs_;  // into yS_ / yS_out_ for the output
  // F_y, F_y' (on the pattern) and dF/dp_i at the point of the last linearisation.
  std::vector<double> jac_y_, jac_yp_, dfdp_;
  std::vector<double> at_y_, at_yp_, at_modes_;
  double at_t_ = 0.0;
  bool at_left_limit_ = false, at_valid_ = false;
  std::exception_ptr failure_;
};

}  // namespace hydromech::solvers
