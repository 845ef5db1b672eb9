#include "solvers/modal_metrics.hpp"

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "solvers/linear_analysis.hpp"

namespace hydromech::solvers {

PolesAt PolesAtFn(const core::Network& net, const SimulationOptions& options) {
  // Keyed by the time; the steady state by -inf (no time of a run).
  auto cache = std::make_shared<std::map<double, std::vector<Pole>>>();
  return [&net, options, cache](std::optional<double> at) {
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
    double t = 0.0;
    std::vector<double> y, yp;
    // OperatingPoint: a negative time is the steady state, t0 the initial state of the options' init.
    OperatingPoint(net, options, at ? *at : -1.0, t, y, yp);
    return cache->emplace(key, Poles(Linearize(net, t, y, yp))).first->second;
  };
}

}  // namespace hydromech::solvers
