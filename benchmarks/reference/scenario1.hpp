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

/// The same table as a --set value for the netlist's signal.Table "u", its steps (t > 0)
/// `delay` seconds later.
inline std::string Scenario1PointsJson(double delay = 0.0) {
  std::string s = "[";
  for (size_t i = 0; i < kScenario1Input.size(); ++i) {
    const auto& [t, u] = kScenario1Input[i];
    s += i ? ",[" : "[";
    s += std::to_string(t > 0.0 ? t + delay : t);
    s += ",";
    s += std::to_string(u);
    s += "]";
  }
  return s + "]";
}

}  // namespace hydromech::reference
