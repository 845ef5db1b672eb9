// Samples for the generic component tests (component_samples.hpp): signal components.
#include "component_samples.hpp"

namespace hydromech::testing {

SampleMap SignalSamples() {
  return {
      {"signal.Constant", {{{{{"k", 2.0}}, {}, {}}}}},
      {"signal.Step", {{{{{"t_step", 0.5}}, {}, {}}}}},
      {"signal.Table", {{{{}, {{"interpolation", "linear"}}, {{"points", {{0.0, 1.0}, {1.0, 2.0}}}}}, {}}}},
      {"signal.Sine", {{{{{"frequency", 2.0}, {"amplitude", 3.0}, {"phase", 0.3}, {"offset", 1.0}}, {}, {}}}}},
      {"signal.Square", {{{{{"frequency", 1.0}, {"duty", 0.3}}, {}, {}}}}},
      {"signal.Triangle", {{{{{"frequency", 1.5}, {"t_start", 0.2}}, {}, {}}}}},
      {"signal.Ramp", {{{{{"duration", 1.0}, {"height", 2.0}}, {}, {}}}}},
      {"signal.Gain", {{{{{"k", 2.5}}, {}, {}}}}},
      {"signal.Sum", {{{{}, {{"signs", "+-"}}, {}}}, {{{}, {{"signs", "+-+-"}}, {}}}}},
      {"signal.Saturation", {{{{{"lower", -1.0}, {"upper", 1.0}}, {}, {}}}}},
      {"signal.PID",
       {{{{{"kp", 2.0}, {"ki", 1.0}, {"kd", 0.1}, {"Tf", 0.01}, {"y_min", -1.0}, {"y_max", 1.0}}, {}, {}}},
        {{{{"kp", 1.0}, {"I0", 0.5}}, {}, {}}}}},
  };
}

}  // namespace hydromech::testing
