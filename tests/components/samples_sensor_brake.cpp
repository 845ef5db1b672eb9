// Samples for the generic component tests (component_samples.hpp): sensor and brake components.
#include "component_samples.hpp"

namespace hydromech::testing {

SampleMap SensorAndBrakeSamples() {
  return {
      {"brake.Disc",
       {{{{{"mu", 0.4}, {"DB", 3.0}}, {}, {}}, {}, {{0, {-1.0, 0.0, 1.0, kNaN}}, {1, {-1.0, 0.0, 1.0}}}, {1}},
        // Clamping forces up to 20 kN against a soft stick: the torque on both sides of the capacity.
        {{{{"mu", 0.4}, {"mu_s", 0.5}, {"DB", 3.0}, {"k_stick", 1e4}, {"d_stick", 1e3}}, {}, {}},
         {{1, {-0.1e4, 2e4}}},
         {{0, {-1.0, 0.0, 1.0, kNaN}}, {1, {-1.0, 0.0, 1.0}}},
         {1}}}},
      {"sensor.Pressure", {{{{}, {}, {}}}}},
      {"sensor.Position", {{{{}, {}, {}}}}},
      {"sensor.Force", {{{{}, {}, {}}}}},
  };
}

}  // namespace hydromech::testing
