#pragma once
// The linearised model of a loaded netlist with one input and one output, named as the user
// names them (docs/linear-analysis.md): `hydromech linearize`, `hydromech freqresp` and the
// Python module's Netlist.linearize / freqresp. An input is a signal (a signal output such
// as u.y, or the signal input it drives) or a real parameter of a component that enters its
// equations affinely (a source's set value: src.p, pump.q); an output is a netlist output
// alias (with its scale) or a probe (vol.a.p, line.a.q, an internal variable, der(...)).
#include <functional>
#include <string>
#include <vector>

#include "netlists/loader.hpp"
#include "solvers/linear_analysis.hpp"

namespace hydromech::solvers {

struct LinearRequest {
  std::string input, output;
  double at = -1.0;           // the operating point: < 0 the steady state at t0, else this time of a run
  SimulationOptions options;  // of the steady state, or of the run from t0 to `at`
};

/// The netlist loaded again with one more override (a parameter input's B column and D are
/// differences of the residual between parameter values).
using ReloadFn = std::function<netlists::LoadedNetlist(const netlists::Override& extra)>;

struct LinearModel {
  DescriptorSystem sys;               // one input, one output
  std::string input_kind;             // "signal" or "parameter"
  std::vector<std::string> warnings;  // Network::TerminationWarnings at the operating point
  std::string input_unit;             // SI: a parameter's declared unit; "" for a signal (the netlist's)
  std::string output_unit;            // the alias's unit or the probe's SI unit
  core::Network::Probe output_probe{};
};

/// Throws core::InputError naming --input or --output for a name that is neither.
LinearModel BuildLinearModel(const netlists::LoadedNetlist& net, const LinearRequest& request, const ReloadFn& reload);

}  // namespace hydromech::solvers
