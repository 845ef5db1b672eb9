#pragma once
// Forward parameter sensitivities of a transient run (SUNDIALS IDAS): along with y(t) the
// integrator carries s_i = dy/dp_i for each parameter p_i, the solution of the linearised DAE
//   F_y s_i + F_y' s_i' + dF/dp_i = 0,
// with F_y and F_y' exact (the network's AD Jacobian) and dF/dp_i from the caller (the fit
// builds the network at p_i +- h and differences the residuals). The run is the plain
// transient's (solvers/transient.hpp: breakpoints, events, recoveries), with the sensitivities
// in the error test (staggered corrector, weights scaled by SensitivityRequest::scale).
//
// Initial sensitivities: init "steady" (the steady state at t0 depends on p):
// s_i(t0) = -F_y^-1 dF/dp_i, s_i'(t0) = 0; init "given": the start values are taken as
// independent of p (s_i = 0 for the differential unknowns; a parameter that sets a start value
// gets no initial sensitivity), the algebraic ones made consistent with the DAE.
//
// Breakpoints and events: the differential unknowns' sensitivities are carried through the
// restart as they are and the algebraic ones made consistent again (IDAS's IDACalcIC). The jump
// terms of a state event, (y'(t-) - y'(t+)) dt_event/dp, are neglected: exact where y' is
// continuous across the event (a contact whose force starts at zero, a hard stop's
// max(0, -K (x - s)), an orifice changing flow direction), not where a mode change makes y'
// jump (a valve that snaps open, friction that sticks at a nonzero force).
//
// Cost: the sensitivities' error test resolves what the state's lets pass (the reduced brake
// system's ringing of the piston on the oil and on its rear stop): its scenario 1 (24 s, rtol
// 1e-6, five parameters, dF/dp from two residuals each) takes 5.8x the steps and 45x the time
// of the plain run.
#include <functional>
#include <vector>

#include "core/network.hpp"
#include "solvers/simulation_options.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers {

/// dF/dp_i at (t, y, y') with the held modes d, written to dfdp (network size). The caller's
/// (the fit: central differences of the residual between networks built at p_i +- h).
/// Its noise matters: round-off of a difference quotient, ~1e-16 |F's terms| / h, reaches the
/// algebraic unknowns' sensitivities undamped and the error test sees it. The reduced brake
/// system's first 3 s with h = 1e-6 |p|: 112k steps at rtol 1e-9, 1.3M at 1e-10, the step
/// collapses to 1e-14 s at 1e-11; with h = 1e-4 |p| (its h^2 truncation is smooth in t and y):
/// 88k and 148k steps.
using ParameterDerivativeFn = std::function<void(int i, double t, const double* y, const double* yp,
                                                 const core::Discrete& d, double* dfdp)>;

struct SensitivityRequest {
  int num_parameters = 0;
  ParameterDerivativeFn dfdp;
  std::vector<double> scale;  // |p_i| typical size (IDAS pbar, for the sensitivities' error weights); empty: 1
  /// The sensitivities in IDAS's error test (exact to the tolerance, 28-45x a plain run on the
  /// brake system) or not (their accuracy follows the state's steps: 2e-4 to 2e-3 relative on
  /// the brake system at rtol 1e-6, about 5x a plain run; ample for a fit's Jacobian).
  bool error_control = true;
};

/// At every output time: y, y', the held modes, and for each parameter i
/// yS[i] = dy/dp_i and ypS[i] = dy'/dp_i (each of net.size()).
using SensitivityOutputFn = std::function<void(double t, const double* y, const double* yp, const core::Discrete& d,
                                               const double* const* yS, const double* const* ypS)>;

/// Simulate with forward sensitivities (IDAS, staggered corrector, sensitivities in the error test).
/// Requires options.reduce == false (throws core::InputError otherwise), at least one parameter,
/// dfdp set and scale empty or one positive value per parameter (InputError). Throws
/// core::SolverError as Simulate does, and when init "steady" meets a singular dF/dy at t0
/// (the steady state's sensitivities are not defined there).
SolverStats SimulateWithSensitivities(const core::Network& net, const SimulationOptions& options,
                                      const SensitivityRequest& request, const SensitivityOutputFn& output);

}  // namespace hydromech::solvers
