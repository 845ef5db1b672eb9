#pragma once
// Netlist format v1 (docs/netlist-format.md): JSON -> component instances,
// nodes and a Network. nlohmann-json stays in this layer.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/network.hpp"
#include "core/registry.hpp"
#include "solvers/report.hpp"              // header only: metric and report specs
#include "solvers/simulation_options.hpp"  // header only: the settings table

namespace hydromech::netlists {

/// `--set NAME=VALUE`: a netlist parameter (`PS`) or a component parameter (`valve.x0`).
/// VALUE is JSON (number, array, string) or, when it is not JSON, a quantity string.
struct Override {
  std::string name;
  std::string value;
};


struct OutputSpec {
  std::string name;      // column header (alias or the variable)
  std::string variable;  // what FindProbe resolves
  double scale = 1.0;    // column = scale * value (SI): a sign flip, a count, 1 / the display unit
  std::string unit;      // the column's unit: "unit" of the netlist (display) or the probe's SI unit
};

struct LoadedNetlist {
  std::string name;
  std::string description;
  std::unique_ptr<core::Network> network;
  solvers::SimulationOptions simulation;
  std::vector<OutputSpec> outputs;
  std::vector<core::Network::Probe> probes;  // one per output
  std::map<std::string, core::Quantity> parameters;  // the netlist's parameters after overrides, SI
  std::vector<solvers::MetricSpec> metrics;           // "metrics" (docs/report.md)
  solvers::ReportSpec report;                         // "report"
};

/// Throws core::InputError with the JSON path of the offending value.
LoadedNetlist LoadNetlistFile(const std::string& path, const std::vector<Override>& overrides,
                              const core::Registry& registry);
LoadedNetlist LoadNetlistText(const std::string& text, const std::string& source, const std::vector<Override>& overrides,
                              const core::Registry& registry, const std::string& base_dir = ".");

/// The two ways LoadNetlistText reads a netlist, for tests that compare them. The document
/// first, then the network (LoadNetlistDocument); or the top circuit built while the text is
/// parsed, never the whole document in memory (LoadNetlistStreamed: a 1e5-node netlist's
/// document was 100 MB). The streamed way takes the usual order only: "parameters",
/// "fluids" and "subcircuits" before "components", no "extends", no --set of a component;
/// for another document it returns nullopt. It throws InputError where what it has read so
/// far is bad (an error, or a name defined further on); LoadNetlistText then reads the
/// document, which names the first error in the document's order. `text` is released once
/// the document is taken, and an error after that is the document's way's too.
LoadedNetlist LoadNetlistDocument(const std::string& text, const std::string& source,
                                  const std::vector<Override>& overrides, const core::Registry& registry,
                                  const std::string& base_dir = ".");
std::optional<LoadedNetlist> LoadNetlistStreamed(std::string& text, const std::string& source,
                                                 const std::vector<Override>& overrides,
                                                 const core::Registry& registry, const std::string& base_dir = ".");

/// An output name as netlists and the CLI write it: a probe name (core::Network::FindProbe)
/// or "der(NAME)", its time derivative. Throws core::InputError naming the unknown part.
core::Network::Probe FindOutputProbe(const core::Network& network, const std::string& name);

/// Converts the column to spec.unit (a display unit of the probe's SI unit `si_unit`: "bar"
/// for "Pa") by dividing spec.scale; sets spec.unit to si_unit when none is given. Throws
/// InputError naming `where` on a unit of another dimension.
void ApplyDisplayUnit(OutputSpec& spec, const std::string& si_unit, const std::string& where);

/// A netlist, subcircuit or sweep spec file's text: not a directory or a device (/dev/zero
/// never ends), at most 64 MiB. Throws core::InputError starting with `what`.
std::string ReadFile(const std::string& path, const std::string& what);

/// Parses "NAME=VALUE" of the CLI.
Override ParseOverride(const std::string& arg);

}  // namespace hydromech::netlists
