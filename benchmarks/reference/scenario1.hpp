#pragma once
// Scenario 1 of the reduced brake system (figs. 4.1b/4.4): from applied, release
// past the rear stop, hold, re-apply, return. Shared by the example, the
// agreement test and the benchmark so that they integrate the same input.
#include <string>
#include <utility>
#include <vector>

namespace hydromech::reference {

inline const std::vector<std::pair<double, double>> kScenario1Input = {
    {0.0, 0.0}, {1.0, 0.05}, {12.0, -0.15}, {16.0, 0.0}};
inline constexpr double kScenario1End = 24.0;

/// The same table as a --set value for the netlist's signal.Table "u".
inline std::string Scenario1PointsJson() {
  std::string s = "[";
  for (size_t i = 0; i < kScenario1Input.size(); ++i) {
    s += (i ? "," : "") + std::string("[") + std::to_string(kScenario1Input[i].first) + "," +
         std::to_string(kScenario1Input[i].second) + "]";
  }
  return s + "]";
}

}  // namespace hydromech::reference
