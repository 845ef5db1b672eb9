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
      {"mechanical.DiscSpringStack",
       {{{{{"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8e-3}, {"Nd", 9.0}, {"F_pre", 75.6e3}}, {}, {}}},
        {{{{"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8e-3}, {"Nd", 9.0}, {"s_pre", 1e-3}, {"wR", 0.04},
           {"v_eps", 1e-3}},
          {},
          {}}}}},
      {"mechanical.BrakeLining", {{{{{"F_pre", 75.6e3}}, {}, {}}}, {{{{"eps_pre", 0.0}}, {}, {}}}}},
      {"mechanical.HardStop", {{{{{"K", 1e10}, {"s_stop", -1e-3}, {"d", 1e5}}, {}, {}}},
                               {{{{"K", 1e8}, {"side", 1.0}}, {}, {}}}}},
      {"mechanical.Gap", {{{{{"play", 2e-3}, {"K", 1e9}, {"d", 1e4}}, {}, {}}}}},
      {"mechanical.Friction", {{{{{"Fc", 500.0}, {"v_eps", 1e-3}}, {}, {}}}}},
      {"mechanical.Inertia", {{{{{"J", 10.0}}, {}, {}}}}},
      {"hydraulic.Piston", {{{{{"A", 74.6e-4}, {"direction", -1.0}}, {}, {}}}}},
      {"hydraulic.Chamber", {{{{{"A", 74.6e-4}, {"direction", -1.0}, {"V_dead", 1e-5}}, {}, {}}},
                             {{{{"A", 74.6e-4}, {"V_dead", 0.0}}, {}, {}}}}},
      {"brake.Disc", {{{{{"mu", 0.4}, {"DB", 3.0}}, {}, {}}}}},
      {"signal.Constant", {{{{{"k", 2.0}}, {}, {}}}}},
      {"signal.Step", {{{{{"t_step", 0.5}}, {}, {}}}}},
      {"signal.Table", {{{{}, {{"interpolation", "linear"}}, {{"points", {{0.0, 1.0}, {1.0, 2.0}}}}}, {}}}},
  };
  return kSamples;
}

}  // namespace hydromech::testing
