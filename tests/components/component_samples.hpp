#pragma once
// Admissible parameter sets for the generic component tests. Every registered
// type needs an entry (the generic test fails for a type without one); add one
// line per new component, with the required parameters and anything that makes
// the sample exercise more of the residual. The test connects and disconnects the
// optional inputs itself and holds the modes at their values; it fails for a type
// whose samples never leave an optional input unconnected or never reach both sides
// of a mode's guard (widen a range, add a sample with f = 0 or stop_width = 0).
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/component.hpp"
#include "core/declaration.hpp"

namespace hydromech::testing {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One admissible parameter set and where to sample it, written with the component's
/// handles:
///   Sample().Set(Orifice::kA, 1e-6).Set(Orifice::kCd, 0.7)
///   Sample().Set(Pump::kQmax, 6.67e-4).Range(Pump::kP, 0.0, 200.0)
///   Sample().Set(Friction::kFc, 500.0).Modes(Friction::kStick, {-1, 0, 1, kNaN}).Unguarded(Friction::kAnchor)
struct ComponentSample {
  core::GivenValues values;
  /// Values a mode is held at in the held evaluations (default 0, 1 and NaN = released):
  /// stick-slip's state -1, 0, +1, its anchor a position.
  std::map<int, std::vector<double>> mode_values = {};
  /// Modes without a guard of their own (stick-slip's anchor): exempt from the check
  /// that each mode was seen on both sides of its guard.
  std::set<int> unguarded_modes = {};
  /// Random local values are nominal * U(lo, hi) (per slot, default -2..2): components
  /// whose equations are only defined on a range narrow it here (Range, by handle).
  std::vector<std::pair<core::Slot, std::pair<double, double>>> slot_ranges = {};

  ComponentSample& Set(const core::RealParam& p, double v) { return Put(values.reals, p, v); }
  ComponentSample& Set(const core::IntParam& p, double v) { return Put(values.reals, p, v); }
  ComponentSample& Set(const core::TextParam& p, std::string v) { return Put(values.texts, p, std::move(v)); }
  ComponentSample& Set(const core::TableParam& p, core::Table v) { return Put(values.tables, p, std::move(v)); }
  /// Draw the slot's value (and derivative) from nominal * U(lo, hi).
  ComponentSample& Range(core::Slot s, double lo, double hi) {
    slot_ranges.push_back({s, {lo, hi}});
    return *this;
  }
  ComponentSample& Modes(core::ModeId m, std::vector<double> v) {
    mode_values[m.index] = std::move(v);
    return *this;
  }
  ComponentSample& Unguarded(core::ModeId m) {
    unguarded_modes.insert(m.index);
    return *this;
  }
  /// The range of local slot k (ports first, then variables).
  std::pair<double, double> RangeOf(int k, int num_ports) const {
    for (const auto& [slot, r] : slot_ranges) {
      if (slot.Local(num_ports) == k) return r;
    }
    return {-2.0, 2.0};
  }

 private:
  template <typename M, typename V>
  ComponentSample& Put(M& map, const core::ParamDecl& p, V v) {
    map[p.name] = std::move(v);
    return *this;
  }
};
using Sample = ComponentSample;

/// type -> samples (a type may have several, e.g. one per model option).
using SampleMap = std::map<std::string, std::vector<ComponentSample>>;
const SampleMap& ComponentSamples();

/// The samples of each group of components (samples_<group>.cpp).
SampleMap HydraulicSamples();
SampleMap LineSamples();
SampleMap MechanicalSamples();
SampleMap SignalSamples();
SampleMap SensorAndBrakeSamples();
SampleMap HoistSamples();

/// The entry of component type C: `Samples<hydraulic::Orifice>({Sample().Set(...), ...})`.
template <typename C>
std::pair<const std::string, std::vector<ComponentSample>> Samples(std::vector<ComponentSample> s) {
  return {C::kDeclaration.type, std::move(s)};
}

}  // namespace hydromech::testing
