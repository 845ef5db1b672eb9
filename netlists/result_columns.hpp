#pragma once
// The columns of a result: the netlist's outputs or a selection of them (the CLI's --output,
// the Python module's `outputs`), each with its probe, its scale and its unit.
#include <string>
#include <vector>

#include "netlists/loader.hpp"

namespace hydromech::netlists {

/// The columns in order: name, unit ("" unknown: a signal), the probe's name (variables: what
/// the output reads, "stand.a.p" for the alias "p_brake"), probe, scale (column = scale * SI value).
struct ResultColumns {
  std::vector<std::string> names, units, variables;
  std::vector<core::Network::Probe> probes;
  std::vector<double> scales;
  void Add(const OutputSpec& spec, const core::Network::Probe& probe) {
    names.push_back(spec.name);
    units.push_back(spec.unit);
    variables.push_back(spec.variable);
    probes.push_back(probe);
    scales.push_back(spec.scale);
  }
};

/// The netlist's outputs when `selection` is empty; else the comma-separated list of output
/// aliases or probe names, each optionally NAME:UNIT in a display unit ("p_brake:bar").
/// Throws core::InputError starting "--output: ".
ResultColumns SelectColumns(const LoadedNetlist& net, const std::string& selection);

/// "a,b,,c" -> {a, b, c}.
std::vector<std::string> SplitList(const std::string& s);

}  // namespace hydromech::netlists
