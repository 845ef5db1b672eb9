// hydraulic.FlowControlValve (docs/hydraulic-laws.md; valve 8 of fig. 2.2):
// constant flow over its pressure range, an orifice pair below the minimum drop
// and in reverse, and the discharge of an accumulator at constant flow (valves
// 15/8 at an emergency stop), all through the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/flow_control_valve.hpp"
#include "components/hydraulic/orifice.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::ExpectRejected;
using testing::MakeComponent;

double Q(double dp, double area) { return hydraulic::OrificeFlow(dp, area, 876.0, 876.0 * 46e-6, 0.611, 0.137); }

constexpr double kQset = 10.0 / 60000.0;

// Steady flow from a source at P through the valve to tank.
double SteadyFlow(double p) {
  const auto net = testing::Load(R"({
    "parameters": {"P": "100 bar"},
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
      "fcv": {"type": "hydraulic.FlowControlValve", "params": {"q_set": "10 l/min"}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["src.a", "fcv.a"], ["fcv.b", "tank.a"]],
    "simulation": {"t_end": 1e-3, "output_interval": 1e-3},
    "outputs": ["fcv.a.q", "fcv.dp_m"]
  })",
                                 {{"P", std::to_string(p)}});
  return testing::Simulate(net, testing::OptionsOf(net))[0][0];
}

TEST(FlowControlValve, HoldsTheSetFlowOverItsPressureRange) {
  // Above the minimum drop the metering drop stays in [dp_set, dp_set + dp_range]:
  // q in [sqrt(dp_set/(dp_set + dp_range)) q_set, q_set] = [0.953, 1] q_set.
  double q_min = 1e9, q_max = 0.0;
  for (double p : {10e5, 20e5, 50e5, 100e5, 145e5, 200e5, 300e5}) {
    const double q = SteadyFlow(p);
    EXPECT_GT(q, 0.95 * kQset) << p;
    EXPECT_LE(q, kQset * (1.0 + 1e-9)) << p;
    if (p >= 20e5) {
      q_min = std::min(q_min, q);
      q_max = std::max(q_max, q);
    }
  }
  EXPECT_LT((q_max - q_min) / kQset, 0.01);  // within 1 % from 20 to 300 bar
}

TEST(FlowControlValve, IsAnOrificePairBelowTheMinimumDropAndInReverse) {
  const auto fcv = MakeComponent<hydraulic::FlowControlValve>({{{"q_set", kQset}}, {}, {}});
  const double a_o = fcv.metering_area(), a_c = 3.0 * a_o;
  EXPECT_NEAR(Q(5.5e5, a_o), kQset, 1e-9 * kQset);  // A_o sized at dp_set + dp_range
  for (double p : {2e5, 4e5, -20e5, -100e5}) {
    // Compensator fully open (metering drop below dp_set): the series pair A_o, A_c,max.
    double lo = std::min(0.0, p), hi = std::max(0.0, p);
    for (int i = 0; i < 200; ++i) {
      const double pm = 0.5 * (lo + hi);
      (Q(p - pm, a_o) > Q(pm, a_c) ? lo : hi) = pm;  // the metering flow falls as p_M rises
    }
    EXPECT_NEAR(SteadyFlow(p), Q(lo, a_c), 1e-6 * std::abs(Q(lo, a_c))) << p;
  }
}

// The valve's own equation, dp_m = OrificeDrop(q_c, A_o) scaled by dp_set, rises in dp_m at
// least as fast as dp_m / dp_set, from zero flow through regulation to the closed compensator
// and in reverse: q_c falls as dp_m rises. That holds where the two orifices' drops have one
// sign, which every solution has (dp_m = OrificeDrop(q_c, A_o) and q_c carry the sign of the
// compensator's drop). (The balance of the two flows, which it replaced, has a slope in dp_m
// that changes by orders of magnitude near zero flow.) The ports carry the metering orifice's flow.
TEST(FlowControlValve, MeteringDropEquationRisesAtLeastAsFastAsTheDrop) {
  for (const double f : {0.0, 0.05}) {
    const auto fcv = MakeComponent<hydraulic::FlowControlValve>({{{"q_set", kQset}, {"f", f}}, {}, {}});
    const double a_o = fcv.metering_area(), dp_set = 5e5;
    for (const double pa : {0.0, 1e3, 2e5, 5.3e5, 6e5, 20e5, 145e5, 300e5}) {
      for (const double pb : {0.0, 0.5 * pa, pa, pa + 1e3, pa + 20e5}) {
        for (double dp = -25e5; dp <= 25e5; dp += 0.0137e5) {
          const double dp_c = pa - dp - pb;
          if (dp * dp_c < 0.0) continue;
          const double h = 1e-3 * std::max(1.0, std::abs(dp)) * 1e-3;
          // locals: p_a, p_b, the area input, dp_m; rows: q_a, q_b, (area), the valve's equation
          const auto lo = testing::Residual(fcv, {pa, pb, 0.0, dp - h});
          const auto hi = testing::Residual(fcv, {pa, pb, 0.0, dp + h});
          const double slope = (hi[3] - lo[3]) / (2.0 * h) * dp_set;
          ASSERT_GT(slope, 1.0 - 1e-6) << "f " << f << ", p_a " << pa << ", p_b " << pb << ", dp_m " << dp;
          const auto mid = testing::Residual(fcv, {pa, pb, 0.0, dp});
          ASSERT_DOUBLE_EQ(mid[0], Q(dp, a_o));
          ASSERT_DOUBLE_EQ(mid[1], -Q(dp, a_o));
        }
      }
    }
  }
}

// An accumulator at 150 bar discharged through the valve to tank; f: its smoothing.
testing::Trajectory Discharge(double f, solvers::SolverStats* stats = nullptr) {
  const auto net = testing::Load(R"({
    "parameters": {"f": 0},
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "acc": {"type": "hydraulic.Accumulator", "params": {"V0": "4 L", "p_pre": "90 bar", "p0": "150 bar"}},
      "fcv": {"type": "hydraulic.FlowControlValve", "params": {"q_set": "10 l/min", "f": "f"}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["acc.a", "fcv.a"], ["fcv.b", "tank.a"]],
    "simulation": {"t_end": 12, "rtol": 1e-8, "atol": 1e-8, "output_interval": "0.5 s", "init": "given"},
    "outputs": ["acc.V", "acc.a.p", "fcv.a.q"]
  })",
                                 {{"f", std::to_string(f)}});
  return testing::Simulate(net, testing::OptionsOf(net), stats);
}

// Valves 15/8 discharging the accumulator at an emergency stop: the liquid volume
// falls linearly at about q_set until the drop reaches the minimum.
TEST(FlowControlValve, DischargesAnAccumulatorAtConstantFlow) {
  const auto tr = Discharge(0.0);
  const double v0 = tr[0][0];
  ASSERT_GT(v0, 1e-3);
  size_t i = 1;
  for (; i < tr.t.size() && tr[1][i] > 10e5; ++i) {
    EXPECT_NEAR(tr[0][i], v0 - kQset * tr.t[i], 0.05 * kQset * tr.t[i]) << tr.t[i];
  }
  EXPECT_GT(i, 8u);             // held its flow for several seconds
  EXPECT_LT(tr[1].back(), 1e5);  // and emptied the accumulator: V_L = 1.5 L at 10 l/min takes 9 s
  EXPECT_LE(tr[0].back(), 0.0);
}

// The default f = 0: the compensator's clamp is exact, and where the falling pressure no
// longer holds the set flow it opens fully (an event, mode `open`). The C1 smoothing
// (f = 0.01) differs only inside 0.5 % of dp_range at the clamp's ends: the discharged
// volumes agree within 0.1 % of the 1.5 L.
TEST(FlowControlValve, ExactCompensatorClampSwitchesByEventsAndAgreesWithTheSmoothing) {
  solvers::SolverStats exact_stats, smooth_stats;
  const auto exact = Discharge(0.0, &exact_stats);
  const auto smooth = Discharge(0.01, &smooth_stats);
  EXPECT_GE(exact_stats.events, 1);
  EXPECT_EQ(smooth_stats.events, 0);
  ASSERT_EQ(exact.t.size(), smooth.t.size());
  for (size_t i = 0; i < exact.t.size(); ++i) {
    EXPECT_NEAR(exact[0][i], smooth[0][i], 1.5e-6) << exact.t[i];
  }
}

// A_o from at most one of q_set and A_o (declared alternatives); without either the input
// area gives it, and A_c_max has no default then.
TEST(FlowControlValve, MeteringAreaFromQsetOrAoNotBoth) {
  using hydraulic::FlowControlValve;
  ExpectRejected<FlowControlValve>({{{"q_set", kQset}, {"A_o", 5e-6}}, {}, {}},
                                   "components.c.params.q_set: give q_set, or A_o, not both q_set and A_o");
  ExpectRejected<FlowControlValve>({{}, {}, {}}, "components.c.params.A_c_max: give A_c_max when the metering area");
  ExpectRejected<FlowControlValve>({{{"A_o", 5e-6}, {"dp_set", 0.0}}, {}, {}},
                                   "components.c.params.dp_set: must be positive");
  ExpectRejected<FlowControlValve>({{{"A_o", 5e-6}, {"A_leak", 2e-5}}, {}, {}},
                                   "components.c.params.A_leak: must be below the full-open area");
  EXPECT_NO_THROW(MakeComponent<FlowControlValve>({{{"A_c_max", 1e-5}}, {}, {}}));
}

}  // namespace
}  // namespace hydromech
