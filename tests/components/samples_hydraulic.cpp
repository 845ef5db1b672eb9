// Samples for the generic component tests (component_samples.hpp): hydraulic components.
#include "component_samples.hpp"
#include "components/hydraulic/orifice.hpp"
#include "components/hydraulic/servo_valve.hpp"
#include "components/hydraulic/volume.hpp"

namespace hydromech::testing {

SampleMap HydraulicSamples() {
  using hydraulic::Orifice;
  using hydraulic::ServoValve;
  return {
      {"hydraulic.PressureSource", {{{{{"p", 1e6}}, {}, {}}}}},
      {"hydraulic.Tank", {{{{{"p", 1e5}}, {}, {}}}}},
      Samples<hydraulic::Volume>({Sample().Set(hydraulic::Volume::kV, 1e-3)}),
      {"hydraulic.LaminarRestriction", {{{{{"G", 1e-11}}, {}, {}}}, {{{{"L", 2.0}, {"d", 0.01}}, {}, {}}}}},
      {"hydraulic.FlowSource", {{{{{"q", 1e-4}}, {}, {}}}}},
      Samples<Orifice>({Sample().Set(Orifice::kD, 1e-3),
                        Sample().Set(Orifice::kAreaParam, 1e-6).Set(Orifice::kCd, 0.7).Set(Orifice::kDelta, 0.2)}),
      {"hydraulic.Accumulator",
       {{{{{"V0", 1e-3}, {"p_pre", 50e5}}, {}, {}}, {{1, {-0.01, 0.97}}}},
        {{{{"V0", 1e-3}, {"p_pre", 50e5}, {"G_in", 1e-9}, {"tau_th", 1.0}}, {}, {}}, {{1, {-0.01, 0.9}}, {2, {0.5, 1.5}}}},
        {{{{"V0", 4e-3}, {"p_pre", 90e5}, {"n", 1.0}, {"V_dead", 1e-3}, {"K_s", 1e13}}, {}, {}}, {{1, {-0.5, 3.2}}}},
        // Exact stops (events): V_L on both sides of the empty (0) and full (V_C) stops.
        {{{{"V0", 1e-3}, {"p_pre", 50e5}, {"stop_width", 0.0}}, {}, {}}, {{1, {-0.2, 1.2}}}},
        {{{{"V0", 1e-3}, {"p_pre", 50e5}, {"stop_width", 0.0}, {"G_in", 1e-9}, {"tau_th", 1.0}}, {}, {}},
         {{1, {-0.2, 1.2}}, {2, {0.5, 1.5}}}},
        // Wide C1 stops (stop_width 0.1 of V_C): random V_L lands inside the smoothing.
        {{{{"V0", 1e-3}, {"p_pre", 50e5}, {"stop_width", 0.1}}, {}, {}}, {{1, {-0.15, 1.1}}}}}},
      {"hydraulic.ReliefValve",
       {{{{{"p_crack", 100e5}, {"q_nom", 6.67e-4}}, {}, {}}, {{0, {0.0, 300.0}}, {1, {0.0, 5.0}}, {2, {90e5, 110e5}}}},
        {{{{"p_crack", 60e5}, {"p_full", 66e5}, {"A_max", 1e-5}}, {{"control", "gauge"}}, {}},
         {{0, {0.0, 100.0}}, {1, {0.0, 5.0}}, {2, {50e5, 70e5}}}},
        {{{{"p_crack", 100e5}, {"q_nom", 6.67e-4}, {"f", 0.0}}, {}, {}},
         {{0, {90.0, 115.0}}, {1, {0.0, 5.0}}, {2, {95e5, 105e5}}}},
        {{{{"p_crack", 100e5}, {"q_nom", 6.67e-4}, {"f", 0.5}}, {}, {}},
         {{0, {95.0, 110.0}}, {1, {0.0, 2.0}}, {2, {99e5, 101e5}}}}}},
      {"hydraulic.ReliefValveDynamic",
       {{{{{"d_s", 8e-3}, {"p_crack", 100e5}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}, {"K_ff", 0.4}}, {}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {90e5, 110e5}}, {3, {-0.1, 1.2}}}},
        {{{{"d_s", 8e-3}, {"p_crack", 100e5}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}, {"alpha", 0.5}, {"b", 20.0}},
          {},
          {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {90e5, 110e5}}, {3, {-0.1, 1.2}}}},
        {{{{"d_s", 8e-3}, {"p_crack", 100e5}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}, {"stop_width", 0.0}}, {}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {90e5, 110e5}}, {3, {-0.3, 1.3}}}},
        {{{{"d_s", 8e-3}, {"p_crack", 100e5}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}, {"stop_width", 0.1}}, {}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {90e5, 110e5}}, {3, {-0.1, 1.1}}}}}},
      {"hydraulic.CheckValve",
       {{{{{"d", 5e-3}}, {}, {}}, {{0, {-5.0, 5.0}}, {1, {-5.0, 5.0}}}},
        {{{{"d", 5e-3}, {"f", 0.0}}, {}, {}}, {{0, {-1.0, 3.0}}, {1, {0.0, 1.0}}}},
        // Wide smoothing (f = 0.5): the quadratic blends cover half of the opening range.
        {{{{"d", 5e-3}, {"f", 0.5}}, {}, {}}, {{0, {0.3, 2.0}}, {1, {0.0, 0.2}}}}}},
      {"hydraulic.DirectionalValve22",
       {{{{{"q_nom", 6.67e-4}}, {}, {}}, {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.0, 1.0}}, {3, {-0.1, 1.1}}}},
        {{{{"A_max", 1e-5}, {"overlap", 0.2}}, {{"normally", "open"}, {"actuator", "ramp"}}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.0, 1.0}}, {3, {-0.1, 1.1}}}},
        {{{{"q_nom", 6.67e-4}, {"f", 0.0}}, {}, {}}, {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.0, 1.0}}, {3, {-0.2, 1.2}}}},
        {{{{"A_max", 1e-5}, {"overlap", 0.2}, {"f", 0.0}}, {{"normally", "open"}, {"actuator", "ramp"}}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.0, 1.0}}, {3, {-0.2, 1.2}}}}}},
      {"hydraulic.FlowControlValve",
       {{{{{"q_set", 1.67e-4}, {"A_c_max", 0.1}}, {}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.02, 0.05}}, {3, {-10.0, 20.0}}}},
        {{{{"A_o", 5e-6}, {"A_c_max", 0.1}, {"dp_set", 3e5}}, {}, {}},
         {{0, {50.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.02, 0.05}}, {3, {0.0, 20.0}}}},
        // The C1 clamp (f > 0) with the metering drop across the regulation range.
        {{{{"A_o", 5e-6}, {"A_c_max", 0.1}, {"dp_set", 3e5}, {"f", 0.5}}, {}, {}},
         {{0, {50.0, 200.0}}, {1, {0.0, 5.0}}, {2, {0.02, 0.05}}, {3, {2.8, 3.8}}}}}},
      {"hydraulic.Pump",
       {{{{{"q_max", 6.67e-4}, {"p_set", 150e5}}, {}, {}},
         {{0, {0.0, 200.0}}, {1, {0.0, 2.0}}, {2, {0.0, 1.0}}, {3, {0.0, 1.0}}}},
        {{{{"q_max", 6.67e-4}, {"p_set", 150e5}, {"tau", 0.05}, {"G_leak", 1e-12}}, {}, {}},
         {{0, {130.0, 160.0}}, {1, {0.0, 2.0}}, {2, {0.0, 1.0}}, {3, {0.0, 1.0}}}},
        {{{{"q_max", 6.67e-4}, {"p_set", 150e5}, {"tau", 0.05}, {"f", 0.0}}, {}, {}},
         {{0, {140.0, 155.0}}, {1, {0.0, 2.0}}, {2, {0.0, 1.0}}, {3, {0.0, 1.0}}}},
        {{{{"q_max", 6.67e-4}, {"p_set", 150e5}, {"f", 0.5}}, {}, {}},
         {{0, {143.0, 152.0}}, {1, {0.0, 1.0}}, {2, {0.0, 1.0}}, {3, {0.0, 1.0}}}}}},
      {"hydraulic.Piston", {{{{{"A", 74.6e-4}, {"direction", -1.0}}, {}, {}}}}},
      {"hydraulic.Chamber", {{{{{"A", 74.6e-4}, {"direction", -1.0}, {"V_dead", 1e-5}}, {}, {}}},
                             {{{{"A", 74.6e-4}, {"V_dead", 0.0}}, {}, {}}}}},
      Samples<ServoValve>(
          {Sample()
               .Set(ServoValve::kW, 14.3e-6)
               .Set(ServoValve::kX0, 0.0165)
               .Set(ServoValve::kPAx0, 0.82)
               .Set(ServoValve::kW0, 160.0)
               .Set(ServoValve::kZeta, 0.6)
               .Set(ServoValve::kU0, -0.02),
           Sample()  // the rating parameterisation (4.2-4.8)
               .Set(ServoValve::kQRated, 40.0 / 60000.0)
               .Set(ServoValve::kIRated, 0.3)
               .Set(ServoValve::kILin, 0.249)
               .Set(ServoValve::kQS0, 1.0 / 60000.0)
               .Set(ServoValve::kDpQS0, 210e5)
               .Set(ServoValve::kK, 0.5)
               .Set(ServoValve::kW0, 100.0)
               .Set(ServoValve::kZeta, 0.7)
               .Set(ServoValve::kCd, 0.611)
               .Set(ServoValve::kDelta, 0.137),
           Sample()  // the C1 blend instead of the event, sampled inside it
               .Set(ServoValve::kW, 14.3e-6)
               .Set(ServoValve::kX0, 0.0165)
               .Set(ServoValve::kPAx0, 0.82)
               .Set(ServoValve::kW0, 160.0)
               .Set(ServoValve::kZeta, 0.6)
               .Set(ServoValve::kXSmooth, 0.005)
               .Range(ServoValve::kSpool, -0.1, 0.1)}),
  };
}

}  // namespace hydromech::testing
