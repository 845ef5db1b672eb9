#pragma once
// The network's side of the "resonance" metrics (solvers/metrics.hpp, docs/report.md):
// the poles of the network linearised at an operating point, for EvaluateMetrics. The
// report (hydromech report) and the sweep's runner call it on their own network.
#include <utility>
#include <vector>

#include "core/network.hpp"
#include "solvers/metrics.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers {

/// Networks with more unknowns than this get no poles (the eigenproblem is dense); a
/// resonance metric on them is undefined (the same bound as hydromech linearize's default).
constexpr int kMaxModalStates = 3000;

/// The states of a run at the operating points of its resonance metrics, kept while it runs
/// so that PolesAtFn needs no second simulation to them. Give it every output row of the
/// run (Offer, from the Simulate output function); it keeps the rows at the wanted times
/// (solvers::ResonanceTimes), found when a time is on the output grid (t0 + k
/// output_interval, to 1e-9 relative); another time is simulated for when asked.
class RunStates {
 public:
  explicit RunStates(std::vector<double> times) : times_(std::move(times)) {}
  void Offer(double t, const double* y, const double* yp, int n);
  /// The kept state at t; false if there is none.
  bool Find(double t, std::vector<double>& y, std::vector<double>& yp) const;

 private:
  struct State {
    double t;
    std::vector<double> y, yp;
  };
  std::vector<double> times_;
  std::vector<State> kept_;
};

/// The PolesAt callback for `net`: Poles(Linearize(...)) at OperatingPoint (nullopt: the
/// steady state at t0; a time t: the state at t of a run from t0 with `options`, t = t0
/// the netlist's initial state), or at the state `run` kept there. Each operating point is
/// computed once and kept, so two metrics at the same point (its f_n and its zeta) cost one
/// simulation. `net` and `run` must outlive the callback; `options` is copied. Throws
/// core::SolverError (the metric is then undefined with the message) when the operating
/// point or the poles cannot be computed, core::InputError for a time before t0.
PolesAt PolesAtFn(const core::Network& net, const SimulationOptions& options, const RunStates* run = nullptr);

}  // namespace hydromech::solvers
