#pragma once
// The "metrics" and "report" blocks of a netlist (docs/report.md) as plain specs; the
// expressions in them stay text and are evaluated against the parameters after a run.
#include <string>
#include <vector>

#include "netlists/json_access.hpp"
#include "solvers/report.hpp"

namespace hydromech::netlists {

/// "metrics": {name: {"kind": ..., "of": ..., ...}, ...} in order; a null entry (an
/// "extends" deleting a base's metric) is skipped. Throws core::InputError with the path.
std::vector<solvers::MetricSpec> LoadMetricSpecs(const Json& root);
solvers::ReportSpec LoadReportSpec(const Json& root);

/// The names a metric's "kind" takes (sorted), and a crossing's "direction".
std::vector<std::string> MetricKindNames();
std::vector<std::string> MetricDirectionNames();

}  // namespace hydromech::netlists
