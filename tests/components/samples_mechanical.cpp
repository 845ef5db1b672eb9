// Samples for the generic component tests (component_samples.hpp): mechanical components.
#include "component_samples.hpp"

namespace hydromech::testing {

SampleMap MechanicalSamples() {
  return {
      {"mechanical.Fixed", {{{{{"s0", 0.01}}, {}, {}}}}},
      {"mechanical.Mass", {{{{{"m", 43.0}}, {}, {}}}}},
      {"mechanical.Spring", {{{{{"c", 5e6}, {"s_rel0", 1e-3}}, {}, {}}}}},
      {"mechanical.Damper", {{{{{"d", 1e3}}, {}, {}}}}},
      {"mechanical.ForceSource", {{{{{"F", 100.0}}, {}, {}}}}},
      {"mechanical.TorqueSource", {{{{{"tau", 100.0}}, {}, {}}}}},
      {"mechanical.DiscSpringStack",
       {{{{{"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8e-3}, {"Nd", 9.0}, {"F_pre", 75.6e3}}, {}, {}}},
        {{{{"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8e-3}, {"Nd", 9.0}, {"s_pre", 1e-3}, {"wR", 0.04},
           {"v_eps", 1e-3}},
          {{"friction_model", "tanh"}},
          {}}},
        {{{{"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8e-3}, {"Nd", 9.0}, {"s_pre", 1e-3}, {"wR", 0.04},
           {"v_eps", 1e-3}},
          {},
          {}}}}},
      {"mechanical.BrakeLining", {{{{{"F_pre", 75.6e3}}, {}, {}}}, {{{{"eps_pre", 0.0}}, {}, {}}}}},
      {"mechanical.HardStop", {{{{{"K", 1e10}, {"s_stop", -1e-3}, {"d", 1e5}}, {}, {}}},
                               {{{{"K", 1e8}, {"side", 1.0}}, {}, {}}}}},
      {"mechanical.Gap", {{{{{"play", 2e-3}, {"K", 1e9}, {"d", 1e4}}, {}, {}}}}},
      {"mechanical.Friction",
       {{{{{"Fc", 500.0}, {"v_eps", 1e-3}}, {}, {}}, {}, {{0, {-1.0, 0.0, 1.0, kNaN}}, {1, {-2e-3, 0.0, 2e-3}}}, {1}},
        {{{{"Fc", 500.0}, {"Fs", 600.0}, {"k_stick", 2e5}, {"d_stick", 1e4}}, {}, {}},
         {},
         {{0, {-1.0, 0.0, 1.0, kNaN}}, {1, {-2e-3, 0.0, 2e-3}}},
         {1}}}},
      {"mechanical.Inertia", {{{{{"J", 10.0}}, {}, {}}}}},
  };
}

}  // namespace hydromech::testing
