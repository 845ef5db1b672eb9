#pragma once
// The simulation settings, declared once: each entry of SimulationOptionTable() is a key of a
// netlist's "simulation" block, a flag of `hydromech run`, its unit, its bounds and its help
// line. The loader (netlists/loader.cpp), the CLI's parser and its usage text, and Validate
// all read the table: a new option is one field of SimulationOptions and one entry here.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace hydromech::solvers {

enum class InitMode { kSteady, kGiven };

struct SimulationOptions {
  double t0 = 0.0;
  double t_end = 1.0;
  double rtol = 1e-6;
  double atol = 1e-6;  // scale: absolute tolerance of variable j = atol * nominal_j
  double output_interval = 1e-3;
  InitMode init = InitMode::kSteady;
  double max_step = 0.0;  // 0: no limit
  /// Remove constants and dangling algebraic unknowns before integrating
  /// (core/reduction.hpp; docs/performance.md). Sensitivities run on the whole network.
  bool reduce = true;
  /// After every event, BDF order <= 2 for this long at rtol >= 1e-4, for this times
  /// sqrt(rtol / 1e-4) at tighter tolerances (0: off; LowOrderDwell, docs/events.md step 8).
  double low_order_after_events = 0.02;
  /// The largest BDF order, a whole number 1-5 (IDA's 5 by default). Orders 3-5 are not stable
  /// near the imaginary axis: a lightly damped ringing that lasts (a piston on its stop while the
  /// seal sticks) holds them at tiny steps, which order 2 (A-stable) takes in long ones.
  double max_order = 5;
  /// Newton's convergence test inside a step: the corrector's estimated remaining error at most
  /// this share of the error test's tolerance (IDA's epcon; its default 0.33). Ours is smaller:
  /// with a Jacobian kept for hundreds of steps, one iteration passed IDA's test with an error
  /// that then entered the truncation-error estimate, and a stiff network (a small port volume,
  /// a controller's algebraic error) sat at order 1 and a constant microsecond step for seconds
  /// (docs/performance.md, "Newton's share of the error test").
  double newton_coefficient = 0.05;
};

/// The low-order dwell after an event at the run's tolerance: the unresolved ringing it
/// damps shrinks as the steps resolve more of it, and at tight tolerances the dwell only
/// costs steps (docs/performance.md).
inline double LowOrderDwell(const SimulationOptions& o) {
  return o.low_order_after_events * std::sqrt(std::min(1.0, o.rtol / 1e-4));
}

/// One setting: where it is read and what it may be.
struct SimulationOption {
  enum class Kind { kReal, kInit, kSwitch };
  enum class Bound { kAny, kPositive, kNonNegative, kBdfOrder };  // kBdfOrder: a whole number 1-5
  const char* key;   // netlist: "simulation": {key: ...}
  const char* flag;  // hydromech run FLAG VALUE (a kSwitch flag takes no value)
  const char* unit;  // SI unit of a kReal ("s", "1")
  const char* help;
  Kind kind = Kind::kReal;
  Bound bound = Bound::kAny;
  double SimulationOptions::*real = nullptr;
  bool SimulationOptions::*on = nullptr;  // kSwitch
  const char* off_flag = nullptr;         // kSwitch: the flag that turns it off ("--no-reduce")
};

inline const std::vector<SimulationOption>& SimulationOptionTable() {
  using K = SimulationOption::Kind;
  using B = SimulationOption::Bound;
  using O = SimulationOptions;
  static const std::vector<SimulationOption> table = {
      {"t0", "--t0", "s", "start time", K::kReal, B::kAny, &O::t0},
      {"t_end", "--t-end", "s", "end time (after t0)", K::kReal, B::kAny, &O::t_end},
      {"rtol", "--rtol", "1", "relative tolerance", K::kReal, B::kPositive, &O::rtol},
      {"atol", "--atol", "1", "absolute tolerance, times each unknown's nominal value", K::kReal, B::kPositive,
       &O::atol},
      {"output_interval", "--output-interval", "s", "time between output rows", K::kReal, B::kPositive,
       &O::output_interval},
      {"max_step", "--max-step", "s", "largest solver step (0: no limit)", K::kReal, B::kNonNegative, &O::max_step},
      {"low_order_after_events", "--low-order-after-events", "s",
       "after each event BDF order <= 2 this long, times sqrt(rtol/1e-4) below rtol 1e-4 (default 20 ms, 0: off)",
       K::kReal, B::kNonNegative, &O::low_order_after_events},
      {"max_order", "--max-order", "1",
       "largest BDF order, 1-5 (default 5; 2 is A-stable: for a lightly damped ringing that holds orders 3-5 at tiny steps)",
       K::kReal, B::kBdfOrder, &O::max_order},
      {"newton_coefficient", "--newton-coefficient", "1",
       "Newton's remaining error in a step, as a share of the error test's tolerance (default 0.05; IDA's own 0.33)",
       K::kReal, B::kPositive, &O::newton_coefficient},
      {"init", "--init", "", "steady (the steady state at t0, or the steady motion at the start velocities) or given (the start values)", K::kInit},
      {"reduce", "--reduce", "", "remove constants and dangling unknowns before integrating (default; off: --no-reduce)",
       K::kSwitch, B::kAny, nullptr, &O::reduce, "--no-reduce"},
  };
  return table;
}

/// The table's entry for a CLI flag ("--rtol", or a switch's off flag "--no-reduce"); nullptr if none.
inline const SimulationOption* FindSimulationFlag(const std::string& flag) {
  for (const SimulationOption& o : SimulationOptionTable()) {
    if (flag == o.flag || (o.off_flag != nullptr && flag == o.off_flag)) return &o;
  }
  return nullptr;
}

/// Checks a kReal value against the entry's bound; `where` names it ("simulation.rtol", "--rtol").
inline void CheckReal(const SimulationOption& o, double v, const std::string& where) {
  using B = SimulationOption::Bound;
  const bool order = v >= 1.0 && v <= 5.0 && std::floor(v) == v;
  if (std::isfinite(v) && (o.bound != B::kPositive || v > 0.0) && (o.bound != B::kNonNegative || v >= 0.0) &&
      (o.bound != B::kBdfOrder || order)) {
    return;
  }
  const char* what = o.bound == B::kPositive      ? "must be positive"
                     : o.bound == B::kNonNegative ? "must be >= 0"
                     : o.bound == B::kBdfOrder    ? "must be a whole number from 1 to 5"
                                                  : "must be finite";
  throw core::InputError(where + ": " + what + " (" + o.help + ")");
}

inline void SetReal(SimulationOptions& opt, const SimulationOption& o, double v, const std::string& where) {
  CheckReal(o, v, where);
  opt.*o.real = v;
}

inline void SetInit(SimulationOptions& opt, const std::string& text, const std::string& where) {
  if (text != "steady" && text != "given") {
    throw core::InputError(where + ": expected \"steady\" or \"given\", got \"" + text + "\"");
  }
  opt.init = text == "steady" ? InitMode::kSteady : InitMode::kGiven;
}

/// Every entry's bound and what no single entry can check (options built in code as well).
inline void Validate(const SimulationOptions& opt) {
  for (const SimulationOption& o : SimulationOptionTable()) {
    if (o.kind == SimulationOption::Kind::kReal) CheckReal(o, opt.*o.real, std::string("simulation.") + o.key);
  }
  if (!(opt.t_end > opt.t0)) {
    throw core::InputError("simulation.t_end (--t-end): must be after t0 = " + std::to_string(opt.t0) + " s");
  }
}

/// The flags of the table for a usage text, one per line:
///   "  --t-end X [s]             end time (after t0); netlist key t_end"
inline std::string SimulationFlagsHelp() {
  std::string out;
  for (const SimulationOption& o : SimulationOptionTable()) {
    std::string left = std::string("  ") + o.flag;
    if (o.kind == SimulationOption::Kind::kReal) {
      left += std::string(" X") + (std::string(o.unit) == "1" ? "" : std::string(" [") + o.unit + "]");
    }
    if (o.kind == SimulationOption::Kind::kInit) left += " steady|given";
    if (o.off_flag != nullptr) left += std::string(", ") + o.off_flag;
    left.resize(std::max<size_t>(left.size() + 1, 34), ' ');
    out += left + o.help + "; netlist key " + o.key + "\n";
  }
  return out;
}

}  // namespace hydromech::solvers
