#pragma once
// Consistent initial values with the differential states held: the problem of IDACalcIC
// (IDA_YA_YDP_INIT), solved by KINSOL's exact Newton with a line search. The transient's
// fallback when IDACalcIC's modified Newton gives up: its convergence-rate test stops a
// Newton that is slow but sure, e.g. a metering orifice's drop started at 0 on the laminar
// side of its square root, where each step moves it a fraction of the way (docs/events.md).
#include <string>

#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

struct ConsistentInitResult {
  bool converged = false;
  long iterations = 0;
  double residual_norm = 0.0;  // scaled max-norm of F at the end
  std::string failure;         // KINSOL's flag and message when not converged
};

/// Solves F(t, y, y') = 0 for y_j where id_j = 0 (algebraic) and y'_j where id_j = 1
/// (differential; y_j held) in place, starting from the values given. `ws` evaluates the
/// model (the network or its reduced DAE) with its held modes; its matrix and KLU are used
/// here, so it must not be one attached to a running integrator. `time_scale` scales the
/// derivatives' steps: a derivative's nominal is nominal_j / time_scale. On failure y and
/// y' hold the last iterate.
ConsistentInitResult SolveConsistentInit(const SundialsWorkspace& ws, double t, double* y, double* yp,
                                         const double* id, const double* nominal, double time_scale);

}  // namespace hydromech::solvers
