#pragma once
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "netlists/loader.hpp"
#include "netlists/result_columns.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/result_writer.hpp"
#include "solvers/transient.hpp"

namespace hydromech::cli {

/// Simulation settings given on the command line (flags of solvers::SimulationOptionTable()),
/// applied over the netlist's "simulation" block in the order given.
using SimulationFlags = std::vector<std::pair<const solvers::SimulationOption*, std::string>>;

/// If args[i] is a simulation flag, takes it (and its value) into flags, advancing i.
bool TakeSimulationFlag(const std::vector<std::string>& args, size_t& i, SimulationFlags& flags);
/// The flags over the netlist's options, then solvers::Validate.
solvers::SimulationOptions WithFlags(solvers::SimulationOptions options, const SimulationFlags& flags);

/// `--jobs N`: a whole number 1-1024 (InputError otherwise).
int ParseJobs(const std::string& text);

/// A quantity argument in SI (`--t-end 250ms`, `--f-min 0.1Hz`); errors name the flag.
double ParseQuantityArgument(const std::string& flag, const std::string& text, const char* unit);
using netlists::SplitList;  // netlists/result_columns.hpp

using solvers::JsonNumber;  // solvers/output_file.hpp
using solvers::JsonString;

struct RunArguments {
  std::string netlist;
  std::string output_file;
  std::vector<netlists::Override> overrides;
  SimulationFlags settings;
  std::string outputs;
  std::string stats_json;
  bool quiet = false;
  bool help = false;
  bool report = false;   // --report (or the report command): metrics, report files
  bool check = false;    // --check: exit code 4 when a limit fails
  std::string from_csv;  // --from RESULT.csv: report on an earlier result
  std::string mat_version;  // --mat-version 5|7.3 (a .mat result)
};

RunArguments ParseRunArguments(const std::vector<std::string>& args, bool report = false);

/// hydromech check / vars (solvers/cli/inspect_commands.cpp) and plot (plot_command.cpp).
int Check(const std::vector<std::string>& args);
int Vars(const std::vector<std::string>& args);
int Plot(const std::vector<std::string>& args);

/// The subcircuit library that `components` lists (solvers/cli/library_dir.cpp).
std::string LibraryDir();

/// The result file at out_path (format from its extension; --mat-version), for the columns;
/// each column's description is the probe it reads (result_files.cpp).
std::unique_ptr<solvers::ResultWriter> OpenResult(const RunArguments& a, const std::string& out_path,
                                                  const netlists::ResultColumns& columns);
/// The netlist's path and text, its name, the --set overrides and the solver statistics.
solvers::RunMetadata RunMetadataOf(const RunArguments& a, const netlists::LoadedNetlist& net,
                                   const solvers::SolverStats& stats);

/// hydromech sweep (sweep_command.cpp, solvers/sweep).
int Sweep(const std::vector<std::string>& args);
/// hydromech fit (fit_command.cpp, solvers/fit).
int Fit(const std::vector<std::string>& args);

/// Linear analysis commands (solvers/linear_analysis).
int Linearize(const std::vector<std::string>& args);
int FrequencyResponse(const std::vector<std::string>& args);

/// hydromech schema: the netlist format's JSON Schema (schema_command.cpp); library_dir: subcircuit files.
int Schema(const std::vector<std::string>& args, const std::string& library_dir);

}  // namespace hydromech::cli
