#pragma once
// The sweep spec (docs/sweeps.md): which netlists (scenarios), which faults (netlist edits),
// which parameters and how they are sampled, which metrics and traces each run keeps, and
// the solver settings. LoadSweepSpec reads and checks it; RunNetlistText composes the netlist
// of one run: an "extends" of its scenario with the fault's edit and the spec's metrics and
// simulation blocks, so that a run is loaded exactly as `hydromech run` loads a netlist.
#include <cstdint>
#include <string>
#include <vector>

#include "netlists/loader.hpp"  // Override
#include "solvers/sweep/sampling.hpp"

namespace hydromech::netlists {

/// A swept parameter: its axis (SI) and how its values are written as a --set VALUE.
struct SweepParameter {
  solvers::sweep::Axis axis;
  std::string path;                 // "parameters.PS": where errors point
  std::string unit;                 // display unit ("bar"; "" dimensionless); tables use it
  double scale = 1.0;               // SI value of one display unit
  std::vector<std::string> labels;  // a list of words ("PQ", "QP"): the values are their indices
  /// The --set VALUE of an SI value: "152.5 bar", or the label of an index.
  std::string OverrideText(double si) const;
  /// The value in the display unit (tables; a label's index as is).
  double Display(double si) const { return labels.empty() ? si / scale : si; }
};

struct SweepScenario {
  std::string name;
  std::string netlist;                 // absolute path
  std::vector<Override> overrides;     // its "set"
};

/// A fault: a netlist edit applied to every scenario (docs/sweeps.md "Fault campaigns").
struct SweepFault {
  std::string name, doc;
  std::vector<Override> overrides;  // "set": parameter changes (a valve stuck: v15.stuck=...)
  std::string edit;                 // "edit": JSON object merged as an "extends" body ("" none)
};

enum class TraceKeep { kNone, kDecimated, kFull };

struct SweepSpec {
  std::string path, dir, text;  // the spec file, its folder, its text
  std::string name;
  std::vector<SweepScenario> scenarios;
  std::vector<SweepFault> faults;   // empty: no campaign
  bool nominal = true;              // with faults: also the run without one
  std::vector<Override> overrides;  // "set": every run
  std::vector<SweepParameter> parameters;
  solvers::sweep::Design design;
  std::string metrics;     // "metrics" JSON object text, merged over each scenario's ("" none)
  std::string simulation;  // "simulation" JSON object text, over each scenario's ("" none)
  TraceKeep traces = TraceKeep::kNone;
  int every = 1;           // kDecimated: every n-th output row (and the last)
  std::string outputs;     // the traces' columns (--output syntax; "" the netlist's outputs)
  double run_wall_limit = 0.0;  // s per run (0: none); a run over it is recorded as "timeout"
};

/// One run of the sweep: its scenario, fault (-1: none) and sample.
struct SweepRun {
  int id = 0;
  int scenario = 0, fault = -1, sample = 0;
};

/// Reads and checks the spec; paths in it are relative to its folder. Throws core::InputError
/// naming the spec's JSON path.
SweepSpec LoadSweepSpec(const std::string& path);
SweepSpec ParseSweepSpec(const std::string& text, const std::string& path);

/// The runs in order: scenarios outermost, then the fault (nominal first), then the sample.
std::vector<SweepRun> PlanRuns(const SweepSpec& spec, int samples);

/// The netlist text of a run (its scenario extended by the fault's edit, the spec's metrics
/// and simulation blocks); load it with base folder spec.dir.
std::string RunNetlistText(const SweepSpec& spec, const SweepRun& run);
/// The --set overrides of a run: the spec's, the scenario's, the sample's, then the fault's
/// (a fault changes the sampled plant).
std::vector<Override> RunOverrides(const SweepSpec& spec, const SweepRun& run, const std::vector<double>& sample);

}  // namespace hydromech::netlists
