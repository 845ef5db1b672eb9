// Samples for the generic component tests (component_samples.hpp): sensor and brake components.
#include "component_samples.hpp"
#include "components/brake/disc.hpp"
#include "components/sensor/force.hpp"
#include "components/sensor/position.hpp"
#include "components/sensor/pressure.hpp"

namespace hydromech::testing {

SampleMap SensorAndBrakeSamples() {
  using brake::Disc;
  return {
      Samples<Disc>({
          Sample()
              .Set(Disc::kMu, 0.4)
              .Set(Disc::kDB, 3.0)
              .Modes(Disc::kState, {-1.0, 0.0, 1.0, kNaN})
              .Modes(Disc::kAnchor, {-1.0, 0.0, 1.0})
              .Unguarded(Disc::kAnchor),
          // Clamping forces up to 20 kN against a soft stick: the torque on both sides of the capacity.
          Sample()
              .Set(Disc::kMu, 0.4)
              .Set(Disc::kMuS, 0.5)
              .Set(Disc::kDB, 3.0)
              .Set(Disc::kKStick, 1e4)
              .Set(Disc::kDStick, 1e3)
              .Range(Disc::kFC, -0.1e4, 2e4)
              .Modes(Disc::kState, {-1.0, 0.0, 1.0, kNaN})
              .Modes(Disc::kAnchor, {-1.0, 0.0, 1.0})
              .Unguarded(Disc::kAnchor),
      }),
      Samples<sensor::Pressure>({Sample()}),
      Samples<sensor::Position>({Sample()}),
      Samples<sensor::Force>({Sample()}),
  };
}

}  // namespace hydromech::testing
