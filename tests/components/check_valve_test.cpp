// hydraulic.CheckValve (docs/hydraulic-laws.md): the static opening law
// and rectification through the solver (check valve 29 behind the pump, fig. 2.1).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/check_valve.hpp"
#include "components/hydraulic/orifice.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using testing::ExpectRejected;
using testing::MakeComponent;
using testing::Residual;

double Q(double dp, double area) { return hydraulic::OrificeFlow(dp, area, 876.0, 876.0 * 46e-6, 0.611, 0.137); }

TEST(CheckValve, OpensAboveCrackingAndOnlyLeaksInReverse) {
  const double a_max = 2e-5, a_leak = 2e-11;
  const auto cv = MakeComponent<hydraulic::CheckValve>({{{"A_max", a_max}, {"p_crack", 0.5e5}, {"p_range", 1e5}}, {}, {}});
  const auto q_at = [&](double dp) { return Residual(cv, {dp + 3e5, 3e5})[0]; };
  EXPECT_NEAR(q_at(0.4e5), Q(0.4e5, a_leak), 1e-15);                     // below cracking: leakage
  EXPECT_NEAR(q_at(1.0e5), Q(1.0e5, a_leak + 0.5 * (a_max - a_leak)), 1e-12);  // half open
  EXPECT_NEAR(q_at(1.5e5), Q(1.5e5, a_max), 1e-12);                      // fully open at p_crack + p_range
  EXPECT_NEAR(q_at(20e5), Q(20e5, a_max), 1e-12);
  EXPECT_NEAR(q_at(-100e5), Q(-100e5, a_leak), 1e-15);                   // reverse: leakage only
  EXPECT_LT(std::abs(q_at(-100e5)) / q_at(20e5), 1e-5);
  // q_nom sizes the area at the full-open drop.
  const auto sized = MakeComponent<hydraulic::CheckValve>({{{"q_nom", 40.0 / 60000.0}}, {}, {}});
  EXPECT_NEAR(Residual(sized, {1.5e5, 0.0})[0], 40.0 / 60000.0, 1e-9);
}

// A source pulse charges a volume through the check valve; when the source falls
// back the valve closes and the volume keeps its pressure (leakage 1e-6 of the area).
TEST(CheckValve, RectifiesAPressurePulse) {
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "u": {"type": "signal.Table", "params": {"points": [[0, 0], [0.1, 50e5], [0.2, 50e5], [0.3, 0]],
                                               "interpolation": "linear"}},
      "src": {"type": "hydraulic.PressureSource"},
      "cv": {"type": "hydraulic.CheckValve", "params": {"d": "4 mm"}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
    },
    "connections": [["u.y", "src.p_in"], ["src.a", "cv.a"], ["cv.b", "vol.a"]],
    "simulation": {"t_end": 1.0, "rtol": 1e-7, "atol": 1e-7, "output_interval": "10 ms", "init": "given"},
    "outputs": ["src.a.p", "vol.a.p", "cv.a.q"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const size_t i_top = 20, i_end = tr.t.size() - 1;  // t = 0.2 s, 1 s
  EXPECT_GT(tr[1][i_top], 50e5 - 1.5e5);  // charged to the source less at most the full-open drop
  EXPECT_LT(tr[1][i_top], 50e5);
  EXPECT_EQ(tr[0][i_end], 0.0);
  EXPECT_GT(tr[1][i_end], tr[1][i_top] - 1e3);  // held: the reverse leakage is negligible
  EXPECT_LT(tr[2][i_end], 0.0);                 // what little flows, flows back
  EXPECT_GT(tr[2][i_end], -1e-9);
}

// The full-open area from exactly one of A_max, d, q_nom (declared alternatives, shared by
// the valves); the leakage area below it.
TEST(CheckValve, FullOpenAreaIsOneOfAmaxDOrQnom) {
  using hydraulic::CheckValve;
  ExpectRejected<CheckValve>({{{"p_crack", 0.5e5}}, {}, {}}, "components.c.params.A_max: give A_max, or d, or q_nom");
  ExpectRejected<CheckValve>({{{"A_max", 1e-5}, {"d", 4e-3}}, {}, {}},
                             "components.c.params.A_max: give A_max, or d, or q_nom, not both A_max and d");
  ExpectRejected<CheckValve>({{{"d", -4e-3}}, {}, {}}, "components.c.params.d: must be positive, got -0.004 m");
  ExpectRejected<CheckValve>({{{"A_max", 1e-5}, {"A_leak", 1e-5}}, {}, {}},
                             "components.c.params.A_leak: must be below the full-open area");
  ExpectRejected<CheckValve>({{{"A_max", 1e-5}, {"p_range", 0.0}}, {}, {}},
                             "components.c.params.p_range: must be positive");
  ExpectRejected<CheckValve>({{{"A_max", 1e-5}, {"f", 1.5}}, {}, {}}, "components.c.params.f: must lie in [0, 1]");
}

}  // namespace
}  // namespace hydromech
