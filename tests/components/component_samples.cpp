#include "component_samples.hpp"

#include <stdexcept>

namespace hydromech::testing {

const SampleMap& ComponentSamples() {
  static const SampleMap kSamples = [] {
    SampleMap all;
    for (SampleMap part : {HydraulicSamples(), LineSamples(), MechanicalSamples(), SignalSamples(),
                           SensorAndBrakeSamples(), HoistSamples()}) {
      for (auto& [type, samples] : part) {
        if (!all.emplace(type, std::move(samples)).second) throw std::logic_error("two sample lists for " + type);
      }
    }
    return all;
  }();
  return kSamples;
}

}  // namespace hydromech::testing
