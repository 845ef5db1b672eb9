#pragma once
// The figures a brake engineer reads from a run (docs/report.md): each metric reduces
// an output column over a time window (value at t, first crossing of a level, min / max
// / mean / peak, change, integral), combines parameters and earlier metrics in an
// expression, or reads a resonance off the poles of the linearised network (through a
// callback: this file knows no network), and is checked against limits. The definitions
// live in the netlist ("metrics": {...}) so that a report, a sweep and a fault campaign
// compute the same figures. Values are SI inside; `unit` is the display unit and gives the dimension that
// expressions see.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "solvers/pole.hpp"

namespace hydromech::solvers {

struct MetricSpec {
  enum class Kind { kAt, kFinal, kCrossing, kMin, kMax, kMean, kPeak, kChange, kIntegral, kExpression, kResonance };
  std::string name;
  std::string path;  // "metrics.t_touch": where errors point
  std::string doc;
  std::string unit = "1";  // display unit; its dimension is the metric's
  Kind kind = Kind::kAt;
  std::string of;          // output column (not for kExpression, kResonance)
  int derivative = 0;      // 0, 1 or 2: of the column's first or second time derivative
  int direction = 0;       // crossing: +1 rising, -1 falling, 0 either
  double scale = 1.0;      // the column is multiplied first (-1: a deceleration from a speed); a
                           // crossing's or an expression's result is multiplied
  // Expressions over the netlist's parameters, earlier metrics, t0 and t_end ("" = unset).
  std::string at;     // kAt: the time; kResonance: the operating point, "steady" (default) or a time
  std::string from;   // window start (default t0)
  std::string to;     // window end (default t_end)
  std::string level;  // kCrossing: the level, in the column's SI unit
  std::string since;  // kCrossing: the time the result counts from (default: from)
  std::string value;  // kExpression; kResonance: "f_n" (default) or "zeta", the figure of the pole found
  std::string max_zeta;  // kResonance: only poles damped less than this (default 0.5)
  std::string f_min;     // kResonance: only poles of at least this natural frequency (default 0)
  std::string min, max;  // limits (in the metric's dimension)
};

/// A run's outputs: times and named columns (the netlist's outputs, SI).
struct Series {
  std::vector<double> t;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::vector<std::string> units;  // per column: its unit ("" unknown: a signal); empty vector: all SI
  const std::vector<double>* Find(const std::string& name) const;
  /// The SI value of one unit of the column `name` (1e5 for a column in bar; 1 when SI or unknown).
  double SiScale(const std::string& name) const;
};

struct MetricResult {
  enum class Status { kNoLimit, kPass, kFail, kUndefined };
  std::string name, doc, unit;
  double value = 0.0;    // SI; NaN when undefined (a level never crossed)
  double display = 0.0;  // value in unit
  double min = 0.0, max = 0.0;  // SI limits; NaN when not given
  Status status = Status::kNoLimit;
  std::string note;  // why undefined, or which limit failed
};

const char* StatusName(MetricResult::Status s);

/// The poles of the network linearised at an operating point (solvers/linear_analysis.hpp):
/// nullopt the steady state at t0 (a resonance's "at": "steady"), else the state at time t of
/// a run from t0 (t = t0: the initial state of the netlist's init). The caller that has the
/// network supplies it (solvers/modal_metrics.hpp: PolesAtFn); it may throw core::SolverError.
using PolesAt = std::function<std::vector<Pole>(std::optional<double> t)>;

/// Checks every metric before a run (names of columns, expressions, dimensions) against
/// placeholder values; throws core::InputError naming the metric's JSON path.
void CheckMetrics(const std::vector<MetricSpec>& metrics, const std::vector<std::string>& columns,
                  const std::map<std::string, core::Quantity>& parameters, double t0, double t_end);

/// The times of the resonance metrics' operating points that are known before the run
/// (their "at" over the parameters, t0 and t_end; not "steady", not one that uses an earlier
/// metric), for a caller that keeps the run's states there (solvers/modal_metrics.hpp).
std::vector<double> ResonanceTimes(const std::vector<MetricSpec>& metrics,
                                   const std::map<std::string, core::Quantity>& parameters, double t0, double t_end);

/// Evaluates the metrics in order (a metric may use the ones before it). A resonance without
/// `poles_at`, or whose linearisation fails (a SolverError), is undefined with a note.
std::vector<MetricResult> EvaluateMetrics(const std::vector<MetricSpec>& metrics, const Series& series,
                                          const std::map<std::string, core::Quantity>& parameters,
                                          const PolesAt& poles_at = nullptr);

}  // namespace hydromech::solvers
