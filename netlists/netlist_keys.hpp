#pragma once
// The keys of each object of a netlist, declared once with what they mean: the loader's
// CheckKeys (netlists/loader.cpp, netlists/metric_specs.cpp) accepts exactly these, and
// `hydromech schema` (netlists/schema.cpp) describes them. The "simulation" keys are
// solvers::SimulationOptionTable(); a component's "params" are its declaration's.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/fluid.hpp"

namespace hydromech::netlists {

struct KeyDoc {
  const char* key;
  const char* doc;
};

inline std::set<std::string> KeyNames(const std::vector<KeyDoc>& keys) {
  std::set<std::string> names;
  for (const KeyDoc& k : keys) names.insert(k.key);
  return names;
}

/// The top level of a netlist.
inline const std::vector<KeyDoc>& NetlistKeys() {
  static const std::vector<KeyDoc> keys = {
      {"$schema", "ignored: the JSON Schema an editor validates the file against (hydromech schema)"},
      {"name", "the netlist's name (messages, the report)"},
      {"description", "one line on what the netlist models (the report)"},
      {"version", "ignored: free for the author (a number or text)"},
      {"notes", "ignored: free text for the reader"},
      {"extends", "a base netlist (path relative to this file) that this one changes"},
      {"disconnect", "with extends: \"instance.port\" taken out of the base's nodes before the connections join"},
      {"parameters", "netlist parameters {name: value}, evaluated in order; values below may name them"},
      {"fluids", "named fluids {name: {rho, nu, ...}}; a component takes one with \"fluid\""},
      {"subcircuits", "subcircuit types {type name: definition or path of a subcircuit file}"},
      {"components", "the instances {name: {type, params, count, fluid}}"},
      {"connections", "the nodes: each a list of \"instance.port\""},
      {"simulation", "solver settings (each also a flag of hydromech run)"},
      {"outputs", "the result's columns: \"all\" or a list of probes"},
      {"metrics", "figures of a run with their limits (hydromech report)"},
      {"report", "the report's title and plots (hydromech report)"},
  };
  return keys;
}

/// One entry of "components".
inline const std::vector<KeyDoc>& ComponentKeys() {
  static const std::vector<KeyDoc> keys = {
      {"type", "a component type (hydromech components) or a subcircuit type of \"subcircuits\""},
      {"params", "the type's parameters {name: value}"},
      {"count", "multiplicity: stands for this many identical parallel instances (a whole number from 1)"},
      {"fluid", "the name of a fluid of \"fluids\" (default: the only one defined, or the thesis oil)"},
      {"doc", "ignored: a note on the instance"},
  };
  return keys;
}

/// A subcircuit definition (inline in "subcircuits" or a subcircuit file).
inline const std::vector<KeyDoc>& SubcircuitKeys() {
  static const std::vector<KeyDoc> keys = {
      {"$schema", "ignored: the JSON Schema an editor validates the file against"},
      {"name", "the subcircuit's type name (hydromech components lists library files by it)"},
      {"description", "one line on what it models"},
      {"doc", "ignored: a note"},
      {"ports", "exposed ports {name: \"instance.port\" inside}"},
      {"parameters", "the parameters an instance may set {name: default}"},
      {"components", "the inner instances, as in a netlist"},
      {"connections", "the inner nodes, as in a netlist"},
  };
  return keys;
}

/// An entry of "outputs" given as an object.
inline const std::vector<KeyDoc>& OutputKeys() {
  static const std::vector<KeyDoc> keys = {
      {"var", "the probe: \"inst.port\", \"inst.port.p\", \"inst.port.q\", \"inst.var\" or \"der(inst.var)\""},
      {"name", "the column's name (default: var)"},
      {"scale", "a factor on the column (-1: a sign flip)"},
      {"unit", "the display unit of the column (\"bar\"; default the SI unit)"},
      {"doc", "ignored: a note"},
  };
  return keys;
}

/// One entry of "metrics" (docs/report.md).
inline const std::vector<KeyDoc>& MetricKeys() {
  static const std::vector<KeyDoc> keys = {
      {"kind", "what the metric computes from its column (or, resonance, from the linearised network)"},
      {"of", "the output column (not for expr, resonance)"},
      {"derivative", "0, 1 or 2: the column's time derivative taken first"},
      {"direction", "of a crossing: rising, falling or either"},
      {"scale", "a factor on the column first (of a crossing or an expression: on the result)"},
      {"at", "the time of an 'at' metric; a resonance's operating point: steady (default) or a time"},
      {"from", "start of the window (default the run's start)"},
      {"to", "end of the window (default the run's end)"},
      {"level", "the level a crossing crosses"},
      {"since", "a crossing is timed from here (default from)"},
      {"value", "the expression of an 'expr' metric; a resonance's figure: f_n (default) or zeta"},
      {"max_zeta", "a resonance: only poles with a damping ratio below this (default 0.5)"},
      {"f_min", "a resonance: only poles of at least this natural frequency (default 0)"},
      {"min", "lower limit"},
      {"max", "upper limit"},
      {"unit", "display unit and dimension of the metric (default 1)"},
      {"doc", "what the figure means (shown in the report)"},
  };
  return keys;
}

inline const std::vector<KeyDoc>& ReportKeys() {
  static const std::vector<KeyDoc> keys = {
      {"title", "the report's title"},
      {"plots", "the panels of the report's PNG"},
      {"doc", "ignored: a note"},
  };
  return keys;
}

inline const std::vector<KeyDoc>& PlotKeys() {
  static const std::vector<KeyDoc> keys = {
      {"title", "the panel's title"},
      {"y", "the columns, \"column\" or \"column:unit\""},
      {"from", "start of the time axis"},
      {"to", "end of the time axis"},
  };
  return keys;
}

/// A real-valued key of a fluid definition (core/fluid.hpp).
struct FluidKey {
  const char* key;
  const char* unit;
  const char* doc;
  double core::Fluid::*member;
};

inline const std::vector<FluidKey>& FluidRealKeys() {
  static const std::vector<FluidKey> keys = {
      {"rho", "kg/m^3", "density (table 4.1: 876 kg/m^3)", &core::Fluid::rho},
      {"nu", "m^2/s", "kinematic viscosity at the reference temperature T0 (46 cSt)", &core::Fluid::nu},
      {"lambda", "1/K", "viscosity-temperature coefficient: mu = rho nu exp(-lambda (T - T0)) (3.63)",
       &core::Fluid::lambda},
      {"T", "K", "oil temperature (an absolute temperature; enters the viscosity, 3.63)", &core::Fluid::T},
      {"T0", "K", "reference temperature at which nu is given (3.63)", &core::Fluid::T0},
      {"beta_l", "Pa", "bulk modulus of the liquid (\"liquid\": \"constant\"; table 4.1: 1.8 GPa)",
       &core::Fluid::beta_l},
      {"K0", "Pa", "bulk modulus at P = 0 of the secant law K = K0 + m P (3.17) of the pressure-dependent liquid "
                   "models (default: beta_l)",
       &core::Fluid::K0},
      {"m", "1", "pressure coefficient of the secant law K = K0 + m P (3.17); about 5.6 for a mineral oil",
       &core::Fluid::m},
      {"R", "1", "volume fraction of entrained air at atmospheric pressure, Vg0/Vl0 (3.48, 3.49); 0: none",
       &core::Fluid::R},
      {"gamma", "1", "polytropic index of the air, beta_g = gamma (P + P0) (3.43); 1.4: adiabatic",
       &core::Fluid::gamma},
      {"P0", "Pa", "absolute atmospheric pressure (the air law 3.40-3.49)", &core::Fluid::P0},
  };
  return keys;
}

/// "liquid": the liquid's bulk modulus law (core::LiquidBulkModel).
inline const std::vector<std::pair<const char*, core::LiquidBulkModel>>& LiquidModels() {
  static const std::vector<std::pair<const char*, core::LiquidBulkModel>> models = {
      {"constant", core::LiquidBulkModel::kConstant},
      {"secant", core::LiquidBulkModel::kSecant},
      {"tangent", core::LiquidBulkModel::kTangent},
      {"tangent_true_strain", core::LiquidBulkModel::kTangentTrueStrain}};
  return models;
}

/// "air": the effective bulk modulus with entrained air (core::AirModel).
inline const std::vector<std::pair<const char*, core::AirModel>>& AirModels() {
  static const std::vector<std::pair<const char*, core::AirModel>> models = {
      {"none", core::AirModel::kNone}, {"cho", core::AirModel::kCho}, {"cho_exp", core::AirModel::kChoExp}};
  return models;
}

/// The text keys of a fluid definition, after FluidRealKeys().
inline const std::vector<KeyDoc>& FluidTextKeys() {
  static const std::vector<KeyDoc> keys = {
      {"liquid", "the liquid's bulk modulus: constant (beta_l), secant (K0 + m P, 3.17), tangent "
                 "((K0 + m P)^2/K0, 3.23) or tangent_true_strain (K0 (1 + (m-1) P/K0)(1 + m P/K0), 3.28)"},
      {"air", "entrained air: none, cho (effective modulus 3.49) or cho_exp (3.48, keeping the liquid's "
              "compression); no effect when R = 0"},
      {"doc", "ignored: a note on the fluid"},
  };
  return keys;
}

}  // namespace hydromech::netlists
