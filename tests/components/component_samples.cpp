#include "component_samples.hpp"

namespace hydromech::testing {

const std::map<std::string, std::vector<ComponentSample>>& ComponentSamples() {
  static const std::map<std::string, std::vector<ComponentSample>> kSamples = {
      {"hydraulic.PressureSource", {{{{{"p", 1e6}}, {}, {}}}}},
      {"hydraulic.Tank", {{{{{"p", 1e5}}, {}, {}}}}},
      {"hydraulic.Volume", {{{{{"V", 1e-3}}, {}, {}}}}},
      {"hydraulic.LaminarRestriction", {{{{{"G", 1e-11}}, {}, {}}}, {{{{"L", 2.0}, {"d", 0.01}}, {}, {}}}}},
      {"hydraulic.Orifice", {{{{{"d", 1e-3}}, {}, {}}}, {{{{"A", 1e-6}, {"Cd", 0.7}, {"delta", 0.2}}, {}, {}}}}},
      {"mechanical.Fixed", {{{{{"s0", 0.01}}, {}, {}}}}},
      {"mechanical.Mass", {{{{{"m", 43.0}}, {}, {}}}}},
      {"mechanical.Spring", {{{{{"c", 5e6}, {"s_rel0", 1e-3}}, {}, {}}}}},
      {"mechanical.Damper", {{{{{"d", 1e3}}, {}, {}}}}},
      {"mechanical.ForceSource", {{{{{"F", 100.0}}, {}, {}}}}},
      {"signal.Constant", {{{{{"k", 2.0}}, {}, {}}}}},
      {"signal.Step", {{{{{"t_step", 0.5}}, {}, {}}}}},
      {"signal.Table", {{{{}, {{"interpolation", "linear"}}, {{"points", {{0.0, 1.0}, {1.0, 2.0}}}}}, {}}}},
  };
  return kSamples;
}

}  // namespace hydromech::testing
