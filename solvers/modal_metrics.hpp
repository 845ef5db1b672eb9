#pragma once
// The network's side of the "resonance" metrics (solvers/metrics.hpp, docs/report.md):
// the poles of the network linearised at an operating point, for EvaluateMetrics. The
// report (hydromech report) and the sweep's runner call it on their own network.
#include "core/network.hpp"
#include "solvers/metrics.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers {

/// Networks with more unknowns than this get no poles (the eigenproblem is dense); a
/// resonance metric on them is undefined (the same bound as hydromech linearize's default).
constexpr int kMaxModalStates = 3000;

/// The PolesAt callback for `net`: Poles(Linearize(...)) at OperatingPoint (nullopt: the
/// steady state at t0; a time t: the state at t of a run from t0 with `options`, t = t0
/// the netlist's initial state). Each operating point is computed once and kept, so two
/// metrics at the same point (its f_n and its zeta) cost one simulation. `net` must
/// outlive the callback; `options` is copied. Throws core::SolverError (the metric is then
/// undefined with the message) when the operating point or the poles cannot be computed,
/// core::InputError for a time before t0.
PolesAt PolesAtFn(const core::Network& net, const SimulationOptions& options);

}  // namespace hydromech::solvers
