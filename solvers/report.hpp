#pragma once
// The brake engineer's report of a run (docs/report.md): the netlist's metrics with
// their limits as JSON and as a one-page Markdown summary with its plots (gnuplot PNG).
#include <map>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "solvers/metrics.hpp"

namespace hydromech::solvers {

/// One panel: columns with display units ("p_brake1" in "bar"), an optional time range.
struct PlotSpec {
  std::string title;
  std::vector<std::pair<std::string, std::string>> y;  // (column, display unit)
  std::string from, to;  // expressions of time over the parameters ("" = whole run)
};

/// "report": {"title": ..., "plots": [...]} of a netlist.
struct ReportSpec {
  std::string title;
  std::vector<PlotSpec> plots;
};

struct ReportInput {
  std::string netlist;      // the file
  std::string name, description;
  std::vector<std::string> overrides;  // "NAME=VALUE" as given
  std::string csv;          // the result file the plots read
  bool csv_result = true;   // false (an HDF5 or MAT result): the plot script carries the series
  const Series* series = nullptr;
  const ReportSpec* spec = nullptr;
  const std::map<std::string, core::Quantity>* parameters = nullptr;
  std::vector<MetricResult> metrics;
  std::string solver_summary;  // steps, events, wall time: one line
};

/// Checks the plots' columns, units and time ranges before a run; throws core::InputError
/// naming "report.plots[i]...".
void CheckReport(const ReportSpec& spec, const std::vector<std::string>& columns,
                 const std::map<std::string, core::Quantity>& parameters);

/// Writes <stem>.report.json, <stem>.report.md and <stem>.png (if there are plots and
/// gnuplot runs; else the Markdown says why). Returns the paths written.
std::vector<std::string> WriteReport(const ReportInput& in, const std::string& stem);

/// No metric beyond its limits, and none with limits undefined (a level never crossed).
bool AllLimitsMet(const std::vector<MetricResult>& metrics);

/// The metrics as a fixed-width table for the terminal.
std::string MetricsTable(const std::vector<MetricResult>& metrics);

}  // namespace hydromech::solvers
