#pragma once
// The sweep's journal (docs/sweeps.md "Resuming"): the finished runs of a sweep, one line
// each, appended to a part file per process in OUT.journal/ and flushed to disk before the
// next run is recorded. A sweep killed at any moment (SIGINT, SIGKILL, a lost node) loses at
// most the runs in progress: a line cut by the kill fails its checksum and is ignored, a
// kept trace is renamed into place before its line is written. Started again with the same
// command, the sweep reads every part file and runs only what no line records.
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "solvers/metrics.hpp"  // Series

namespace hydromech::solvers::sweep {

/// One metric of a run, as the tables give it: in its display unit.
struct MetricValue {
  std::string name, unit, status;  // status: pass, FAIL, undefined (limited, never defined), "" (no limit)
  double value = 0.0;              // NaN when undefined
};

/// What the journal keeps of a finished run.
struct RunRecord {
  int id = -1;
  std::string status;   // ok, input_error, solver_failure, timeout, internal_error
  std::string message;  // the error's text ("" when ok)
  bool limits_met = false;  // ok and every metric within its limits
  std::vector<MetricValue> metrics;
  std::vector<std::pair<std::string, double>> stats;  // StatFields, in order
  bool trace = false;  // a trace file was kept
};

class Journal {
 public:
  /// Opens (creates) the journal folder for a sweep whose spec and netlists have the given
  /// fingerprint. A folder of another fingerprint is bad input unless `restart`, which
  /// empties it first. `part` names this process's file (the MPI rank; 0 alone).
  Journal(std::string dir, const std::string& fingerprint, bool restart, int part);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Every run recorded by any part file, by id (the first record of an id wins).
  std::map<int, RunRecord> ReadAll() const;
  /// Appends one line and flushes it to the disk (fdatasync); safe from several threads.
  void Append(const RunRecord& record);

  /// The trace of run `id`: written beside its final name and renamed into place.
  void WriteTrace(int id, const Series& trace) const;
  Series ReadTrace(int id) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::FILE* part_ = nullptr;
  std::mutex mutex_;
};

/// A stable 64-bit FNV-1a hash as 16 hex digits (the spec's and netlists' fingerprint).
std::string Fingerprint(const std::vector<std::string>& texts);

/// One record as a journal line and back (exposed for the tests); ParseLine returns false for
/// a line that is cut or whose checksum does not match.
std::string FormatLine(const RunRecord& record);
bool ParseLine(const std::string& line, RunRecord& record);

}  // namespace hydromech::solvers::sweep
