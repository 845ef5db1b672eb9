#pragma once
// A run's result file (docs/results.md): opened with the columns, fed the rows as the run
// streams them, committed with the run's metadata. Nothing appears at the target path unless
// Commit succeeds; an earlier file there stays untouched when the run fails. The format
// follows the path's extension: .csv (or none), .h5/.hdf5, .mat (v5, or v7.3 on request).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solvers/metrics.hpp"    // Series
#include "solvers/transient.hpp"  // SolverStats

namespace hydromech::solvers {

/// One column: its name (an output alias or a probe name: "p_brake", "stand.lining.F",
/// "der(vol.a.p)"), its unit ("" unknown: a signal) and a description (the probe it reads).
struct ResultColumn {
  std::string name, unit, description;
};

/// What a result records of its run besides the values.
struct RunMetadata {
  std::string netlist;       // the netlist's path as given
  std::string netlist_text;  // its text (the file itself, before "extends" and --set)
  std::string name, description;       // the netlist's "name" and "description"
  std::vector<std::string> overrides;  // --set NAME=VALUE, in order
  SolverStats stats;
  bool with_stats = true;  // false: the statistics are elsewhere (a sweep's /solver table)
};

/// The solver statistics as named numbers, in the order the stats JSON writes them; `count`
/// for the integer ones.
struct StatField {
  const char* name;
  double value;
  bool count;
};
std::vector<StatField> StatFields(const SolverStats& s);

/// The metadata as the HDF5 and MAT files lay it out (docs/results.md): texts and lists of
/// texts by name, the solver's statistics and its lists (warnings, settled).
struct MetadataFields {
  std::vector<std::pair<const char*, std::string>> texts;
  std::vector<std::pair<const char*, std::vector<std::string>>> lists;
  std::vector<StatField> solver;
  std::vector<std::pair<const char*, std::vector<std::string>>> solver_lists;
};
/// `variables` (VariableNames of the columns), `names`, `units`, `descriptions` and the run's.
MetadataFields LayOutMetadata(const Series& series, const std::vector<std::string>& descriptions,
                              const RunMetadata& meta);

enum class ResultFormat { kCsv, kHdf5, kMat };
enum class MatVersion { kV5, kV73 };

struct ResultFileOptions {
  MatVersion mat_version = MatVersion::kV5;
};

/// The format of `path` by its extension (case-insensitive): .csv or none, .h5 or .hdf5,
/// .mat. Throws core::InputError naming `flag` for any other extension.
ResultFormat ResultFormatOf(const std::string& path, const std::string& flag);
/// "5" or "7.3"; throws core::InputError naming `flag`.
MatVersion ParseMatVersion(const std::string& text, const std::string& flag);

class ResultWriter {
 public:
  virtual ~ResultWriter() = default;
  /// One row: values[k] is column k at time t (as many values as columns).
  virtual void Row(double t, const double* values) = 0;
  /// Writes the metadata (where the format has room for it) and moves the file to its path.
  virtual void Commit(const RunMetadata& meta) = 0;
};

/// Opens the result at `path` in the format of its extension (ResultFormatOf, flag "-o").
/// Throws core::InputError when the file cannot be created.
std::unique_ptr<ResultWriter> OpenResultWriter(const std::string& path, const std::vector<ResultColumn>& columns,
                                               const ResultFileOptions& options = {});

/// The rows kept in memory until Commit, for the formats that write whole columns.
class BufferedResultWriter : public ResultWriter {
 public:
  explicit BufferedResultWriter(const std::vector<ResultColumn>& columns);
  void Row(double t, const double* values) override;

 protected:
  Series series_;                          // names, units, t, columns
  std::vector<std::string> descriptions_;  // per column
};

}  // namespace hydromech::solvers
