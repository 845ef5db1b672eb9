// The run's result file (solvers/results): its writer from -o and --mat-version, and the
// metadata the HDF5 and MAT files record.
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/cli/commands.hpp"

namespace hydromech::cli {

std::unique_ptr<solvers::ResultWriter> OpenResult(const RunArguments& a, const std::string& out_path,
                                                  const netlists::ResultColumns& columns) {
  solvers::ResultFileOptions options;
  if (!a.mat_version.empty()) {
    options.mat_version = solvers::ParseMatVersion(a.mat_version, "--mat-version");
    if (solvers::ResultFormatOf(out_path, "-o") != solvers::ResultFormat::kMat) {
      throw core::InputError("--mat-version: only for a .mat result (-o run.mat), not " + out_path);
    }
  }
  std::vector<solvers::ResultColumn> described;
  for (size_t k = 0; k < columns.names.size(); ++k) {
    described.push_back({columns.names[k], columns.units[k], columns.variables[k]});
  }
  return solvers::OpenResultWriter(out_path, described, options);
}

solvers::RunMetadata RunMetadataOf(const RunArguments& a, const netlists::LoadedNetlist& net,
                                   const solvers::SolverStats& stats) {
  solvers::RunMetadata meta;
  meta.netlist = a.netlist;
  std::ostringstream text;
  text << std::ifstream(a.netlist).rdbuf();
  meta.netlist_text = text.str();
  meta.name = net.name;
  meta.description = net.description;
  for (const netlists::Override& o : a.overrides) meta.overrides.push_back(o.name + "=" + o.value);
  meta.stats = stats;
  return meta;
}

}  // namespace hydromech::cli
