#pragma once
// The JSON Schema (draft 2020-12) of a netlist, generated from what the loader reads: the
// keys of netlists/netlist_keys.hpp, the simulation settings of
// solvers/simulation_options.hpp, the metric kinds, and each registered component type's
// declaration (its "params" with unit, default, bounds and doc; its ports in the type's
// description). `hydromech schema > netlist.schema.json`; docs/netlist-format.md, "Editors".
//
// What a schema cannot say, the loader still checks: that a connection names an instance
// of the netlist, that a subcircuit type is defined in "subcircuits", a value's dimension.
// The root accepts a netlist (or, with SchemaOptions::subcircuit, a subcircuit file: the same
// definitions, rooted at "#/$defs/subcircuit").
#include <string>

#include "core/registry.hpp"

namespace hydromech::netlists {

struct SchemaOptions {
  /// A folder of subcircuit files (netlists/library) whose type names join the completion
  /// of "type"; empty for none.
  std::string library_dir;
  /// The schema of a subcircuit file rather than of a netlist.
  bool subcircuit = false;
};

std::string NetlistSchema(const core::Registry& registry, const SchemaOptions& options = {});

}  // namespace hydromech::netlists
