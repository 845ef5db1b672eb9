// Samples for the generic component tests (component_samples.hpp): lines components.
#include "component_samples.hpp"

namespace hydromech::testing {

SampleMap LineSamples() {
  return {
      {"hydraulic.ModalLine",
       {{{{{"L", 10.0}, {"d", 0.01}, {"N", 3.0}}, {}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 2.0}, {"end_compliance", 1.0}}, {{"form", "QP"}, {"friction", "linear"}}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 3.0}, {"end_compliance", 1.0}}, {{"form", "PP"}}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 2.0}}, {{"form", "QQ"}, {"friction", "lossless"}}, {}}},
        {{{{"L", 5.0}, {"r", 0.004}, {"N", 3.0}, {"beta", 1.2e9}}, {{"form", "QQ"}}, {}}}}},
      {"hydraulic.LumpedLine",
       {{{{{"L", 10.0}, {"d", 0.01}, {"N", 3.0}}, {}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 3.0}, {"nu", 1e-7}}, {{"form", "PP"}, {"friction", "turbulent"}}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 2.0}}, {{"form", "QQ"}, {"unsteady", "trikha"}}, {}}},
        {{{{"L", 10.0}, {"d", 0.01}, {"N", 2.0}}, {{"form", "QP"}}, {}}}}},
  };
}

}  // namespace hydromech::testing
