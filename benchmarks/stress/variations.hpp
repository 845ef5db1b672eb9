#pragma once
// Seeded random variations of the library's netlists (issue 9, item 6): for a named
// scenario and a seed, one physically sensible set of `--set` overrides and solver
// settings, run in-process with a wall-clock limit. Every result carries the
// equivalent `hydromech run ...` command line, so that a failure is reproduced from
// the shell (in the source tree's root) without this library.
//   Variation v = DrawVariation("reduced", 17);
//   RunResult r = RunVariation(v, RunOptions{HYDROMECH_SOURCE_DIR});
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "netlists/loader.hpp"

namespace hydromech::stress {

struct SolverSettings {
  double t_end = 0.0;  // 0: the netlist's simulation.t_end
  double rtol = 1e-6;
  /// Empty: the netlist's simulation.atol; else the reproducer passes --atol.
  std::optional<double> atol;
  bool no_reduce = false;  // --no-reduce: integrate the whole network, without the reduction
};

struct Variation {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string netlist;  // relative to the source tree's root
  std::vector<netlists::Override> overrides;
  SolverSettings solver;
};

enum class ExitKind { kOk, kInputError, kSolverError, kTimeout, kInternalError };
constexpr int kExitKinds = 5;

struct RunResult {
  bool ok = false;
  ExitKind kind = ExitKind::kInternalError;
  std::string message;       // the exception's text (empty when ok)
  double wall_seconds = 0.0;  // load + simulation
  long steps = 0;             // IDA steps taken (also when the run failed)
  std::string command;        // `hydromech run NETLIST --set ... --t-end ... --rtol ...`
};

struct RunOptions {
  std::string source_dir = ".";  // where the netlists are (the repository root)
  double wall_limit_seconds = 60.0;  // per run; beyond it the run fails as a timeout
};

/// "reduced", "estop", "full_caliper".
const std::vector<std::string>& ScenarioNames();
/// Empty when the scenario can run, else why not (a netlist that does not exist yet):
/// such a scenario is skipped, not failed. Throws std::invalid_argument for an unknown name.
std::string Unavailable(const std::string& scenario, const std::string& source_dir);
/// Deterministic for (scenario, seed) on every platform. Throws std::invalid_argument.
Variation DrawVariation(const std::string& scenario, std::uint64_t seed);
/// Loads the netlist with the overrides, simulates with a no-op output; never throws.
RunResult RunVariation(const Variation& variation, const RunOptions& options);
/// The shell command reproducing the run, quoted for sh/bash.
std::string CommandLine(const Variation& variation);
const char* ExitKindName(ExitKind kind);

}  // namespace hydromech::stress
