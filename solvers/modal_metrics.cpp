#include "solvers/modal_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "solvers/linear_analysis.hpp"

namespace hydromech::solvers {

namespace {

bool SameTime(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

void RunStates::Offer(double t, const double* y, const double* yp, int n) {
  for (double want : times_) {
    if (!SameTime(t, want)) continue;
    kept_.push_back({want, std::vector<double>(y, y + n), std::vector<double>(yp, yp + n)});
    return;
  }
}

bool RunStates::Find(double t, std::vector<double>& y, std::vector<double>& yp) const {
  for (const State& s : kept_) {
    if (!SameTime(s.t, t)) continue;
    y = s.y;
    yp = s.yp;
    return true;
  }
  return false;
}

PolesAt PolesAtFn(const core::Network& net, const SimulationOptions& options, const RunStates* run) {
  // Keyed by the time; the steady state by -inf (no time of a run).
  auto cache = std::make_shared<std::map<double, std::vector<Pole>>>();
  return [&net, options, run, cache](std::optional<double> at) {
    const double key = at ? *at : -std::numeric_limits<double>::infinity();
    if (const auto it = cache->find(key); it != cache->end()) return it->second;
    if (net.size() > kMaxModalStates) {
      throw core::SolverError(std::to_string(net.size()) + " unknowns: no poles above " +
                              std::to_string(kMaxModalStates) + " (a dense eigenproblem)");
    }
    if (at && *at < options.t0) {
      throw core::InputError("a resonance at t = " + std::to_string(*at) + " s, before t0 = " +
                             std::to_string(options.t0) + " s");
    }
    double t = at ? *at : options.t0;
    std::vector<double> y, yp;
    // OperatingPoint: a negative time is the steady state, t0 the initial state of the options' init.
    if (!(at && run != nullptr && run->Find(*at, y, yp))) OperatingPoint(net, options, at ? *at : -1.0, t, y, yp);
    return cache->emplace(key, Poles(Linearize(net, t, y, yp))).first->second;
  };
}

}  // namespace hydromech::solvers
