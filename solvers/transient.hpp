#pragma once
// Transient simulation of a network with SUNDIALS IDA, sparse exact Jacobian
// factored by KLU. Output at fixed times through IDA's interpolation (IDAGetDky);
// the integrator stops exactly at input breakpoints and re-initialises there.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/network.hpp"
#include "solvers/simulation_options.hpp"

namespace hydromech::solvers {

struct SolverStats {
  long steps = 0;
  long residual_evals = 0;
  long jacobian_evals = 0;
  long factorizations = 0;  // KLU numeric factorisations (linear solver setups)
  long nonlinear_iterations = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  long reinitialisations = 0;  // at breakpoints and events
  long events = 0;             // mode changes (docs/events.md)
  long recoveries = 0;         // restarts from the last accepted step after a failure
  long sensitivity_residual_evals = 0;  // IDAS's sensitivity residuals (SimulateWithSensitivities)
  long releases = 0;           // chattering components run on their free law for a dwell
  long low_order_dwells = 0;   // stalls integrated at BDF order <= 2 for a dwell
  long exact_newton_inits = 0;  // consistent initialisations IDACalcIC gave up on, solved by exact Newton
  std::vector<std::string> warnings;  // at the initial state (Network::TerminationWarnings)
  long steady_iterations = 0;
  double wall_seconds = 0.0;
  int unknowns = 0;    // integrated
  long nonzeros = 0;
  int eliminated = 0;  // unknowns settled by the reduction
  std::vector<std::string> settled;  // which: "name (constant)" or "name (dangling)"
};

/// Called at every output time with the interpolated y and y' and the held modes (for
/// Network::Evaluate of through variables).
using OutputFn = std::function<void(double t, const double* y, const double* yp, const core::Discrete& d)>;
using ProgressFn = std::function<void(double t)>;

/// Throws SolverError (time, variables with the largest weighted error, their
/// components) when IDA fails.
SolverStats Simulate(const core::Network& net, const SimulationOptions& options, const OutputFn& output,
                     const ProgressFn& progress = nullptr);

/// Consistent initial values at t0 in the chosen mode (used by Simulate and by linear analysis).
void InitialState(const core::Network& net, const SimulationOptions& options, std::vector<double>& y,
                  std::vector<double>& yp, SolverStats* stats = nullptr);

}  // namespace hydromech::solvers
