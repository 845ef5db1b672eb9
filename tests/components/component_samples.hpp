#pragma once
// Admissible parameter sets for the generic component tests. Every registered
// type needs an entry (the generic test fails for a type without one); add one
// line per new component, with the required parameters and anything that makes
// the sample exercise more of the residual. The test connects and disconnects the
// optional inputs itself and holds the modes at their values; it fails for a type
// whose samples never leave an optional input unconnected or never reach both sides
// of a mode's guard (widen a range, add a sample with f = 0 or stop_width = 0).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/component.hpp"

namespace hydromech::testing {

struct ComponentSample {
  core::GivenValues values;
  /// Random local values are nominal * U(lo, hi) (per slot, default -2..2):
  /// components whose equations are only defined on a range narrow it here.
  std::map<int, std::pair<double, double>> ranges;
  /// Values a mode is held at in the held evaluations (default 0, 1 and NaN = released):
  /// stick-slip's state -1, 0, +1, its anchor a position.
  std::map<int, std::vector<double>> mode_values = {};
  /// Modes without a guard of their own (stick-slip's anchor): exempt from the check
  /// that each mode was seen on both sides of its guard.
  std::set<int> unguarded_modes = {};
};

/// type -> samples (a type may have several, e.g. one per model option).
const std::map<std::string, std::vector<ComponentSample>>& ComponentSamples();

}  // namespace hydromech::testing
