#pragma once
// Admissible parameter sets for the generic component tests. Every registered
// type needs an entry (the generic test fails for a type without one); add one
// line per new component, with the required parameters and anything that makes
// the sample exercise more of the residual (connected optional inputs are
// connected by the test).
#include <map>
#include <string>
#include <vector>

#include "core/component.hpp"

namespace hydromech::testing {

struct ComponentSample {
  core::GivenValues values;
  /// Random local values are nominal * U(lo, hi) (per slot, default -2..2):
  /// components whose equations are only defined on a range narrow it here.
  std::map<int, std::pair<double, double>> ranges;
};

/// type -> samples (a type may have several, e.g. one per model option).
const std::map<std::string, std::vector<ComponentSample>>& ComponentSamples();

}  // namespace hydromech::testing
