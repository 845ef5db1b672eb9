#pragma once
#include <optional>
#include <string>
#include <vector>

#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace hydromech::cli {

struct RunArguments {
  std::string netlist;
  std::string output_file;
  std::vector<netlists::Override> overrides;
  std::optional<double> t_end, rtol;
  std::string outputs;
  std::string init;
  std::string stats_json;
  bool quiet = false;
  bool reduce = false;
};

RunArguments ParseRunArguments(const std::vector<std::string>& args);

/// The solver options a netlist's "simulation" block asks for.
solvers::SimulationOptions SimulationOptionsOf(const netlists::SimulationSettings& s);

/// Linear analysis commands (solvers/linear_analysis).
int Linearize(const std::vector<std::string>& args);
int FrequencyResponse(const std::vector<std::string>& args);

}  // namespace hydromech::cli
