#pragma once
// Steady state: F(t, y, y'_0) = 0 for the inputs at t. y'_0 is zero (a state of rest) or
// holds the start velocities that components give (mechanical.Inertia w0, hoist.Pulley w0,
// a conveyance's v0): a steady motion, e.g. a hoist running at constant speed.
// KINSOL (SUNDIALS' Newton solver with line search) on the exact dF/dy, KLU.
#include <vector>

#include "core/network.hpp"

namespace hydromech::solvers {

struct SteadyStateStats {
  long iterations = 0;
  long residual_evals = 0;
  double residual_norm = 0.0;  // scaled max-norm at the solution
};

/// How Newton runs.
struct SteadyStateOptions {
  const core::Discrete* modes = nullptr;  // branches to hold (nullptr: free, each switch follows its guard)
  bool long_steps = false;  // no cap on the Newton step (KINSOL's: 1000 times the scaled start vector)
  const std::vector<double>* yp = nullptr;  // y'_0 held (a steady motion); nullptr: all zero
};

/// Solves in place from the start guess y. Throws SolverError naming the
/// equations with the largest scaled residual when Newton fails.
SteadyStateStats SolveSteadyState(const core::Network& net, double t, std::vector<double>& y,
                                  const SteadyStateOptions& options = {});

}  // namespace hydromech::solvers
