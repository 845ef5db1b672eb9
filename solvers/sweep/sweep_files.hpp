#pragma once
// The sweep's results (docs/sweeps.md "Results"): one HDF5 file with the spec, the per-run
// table (parameters, metrics, status, solver statistics) and the kept traces under
// /runs/<id>, units as attributes; and a summary CSV with one row per run. Both are written
// beside their paths and renamed into place: an earlier result stays whole until the new
// one is complete.
#include <map>
#include <string>
#include <vector>

#include "netlists/sweep_spec.hpp"
#include "solvers/sweep/journal.hpp"

namespace hydromech::solvers::sweep {

/// One column of the table: values in `unit` (a parameter's spec unit, a metric's display
/// unit), NaN where a run has none.
struct TableColumn {
  std::string name, unit, description;
  std::vector<double> values;
};

struct SweepTable {
  std::string name, spec_path, spec_text;
  std::vector<long long> run;
  std::vector<std::string> scenario, fault, status, verdict, message;  // verdict: pass, fail, error
  std::vector<std::string> netlist;                 // the scenario's file
  std::vector<std::vector<std::string>> overrides;  // the run's --set NAME=VALUE
  std::vector<TableColumn> parameters, metrics, solver;
  std::vector<std::vector<std::string>> metric_status;  // [metric][run]: pass, FAIL, undefined, ""
  std::vector<bool> trace;
};

/// The table of every run of the plan, in run order, from the journal's records.
SweepTable MakeSweepTable(const netlists::SweepSpec& spec, const std::vector<netlists::SweepRun>& plan,
                          const std::vector<std::vector<double>>& samples, const std::map<int, RunRecord>& records);

/// Writes OUT (HDF5) and its summary CSV (SummaryCsvPath); returns both paths.
std::vector<std::string> WriteSweepFiles(const std::string& out, const SweepTable& table, const Journal& journal);

}  // namespace hydromech::solvers::sweep
