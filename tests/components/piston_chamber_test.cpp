// Piston and chamber: force, displaced flow and power balance; the chamber's
// continuity (3.107) and the brake stand volume of the reduced model (3.167).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/chamber.hpp"
#include "components/hydraulic/piston.hpp"

namespace hydromech {
namespace {

using testing::ExpectRejected;
using testing::MakeComponent;
using testing::Residual;

constexpr double kA = 74.6e-4;  // table 4.2

TEST(Piston, ForceDirectionAndPowerBalance) {
  for (double direction : {-1.0, 1.0}) {
    const auto piston = MakeComponent<hydraulic::Piston>({{{"A", kA}, {"direction", direction}}, {}, {}});
    const double p = 100e5, v = 3e-3;
    const auto f = Residual(piston, {p, 0.0}, {0.0, v});
    const double q_in = f[0], force_on_flange = -f[1];
    EXPECT_NEAR(force_on_flange, direction * kA * p, 1e-9);
    EXPECT_NEAR(q_in, direction * kA * v, 1e-15);
    // Hydraulic power in = mechanical power delivered to the flange.
    EXPECT_NEAR(p * q_in, force_on_flange * v, 1e-9);
  }
}

TEST(Chamber, Equation3107ContinuityWithMovingWall) {
  core::Fluid oil;
  oil.R = 0.005;  // entrained air: a pressure-dependent beta_e (3.49)
  const double V_dead = 1e-4, s0 = 1e-3;
  const auto chamber =
      MakeComponent<hydraulic::Chamber>({{{"A", kA}, {"direction", -1.0}, {"V_dead", V_dead}, {"s0", s0}}, {}, {}}, oil);
  const double p = 50e5, pdot = 2e7, s = -1.5e-3, v = -4e-3;
  const auto f = Residual(chamber, {p, s}, {pdot, v});
  const double V = V_dead - kA * (s - s0);
  EXPECT_NEAR(f[0], V / oil.EffectiveBulkModulus(p) * pdot - kA * v, 1e-12 * std::abs(kA * v));
  EXPECT_NEAR(f[1], kA * p, 1e-9);  // pressure pushes the flange towards -s
  // Bottomed out far past s0: the capacitance keeps 1e-3 V_dead.
  const auto bottom = Residual(chamber, {p, 1.0}, {pdot, 0.0});
  EXPECT_NEAR(bottom[0], 1e-3 * V_dead / oil.EffectiveBulkModulus(p) * pdot, 1e-15);
}

// (3.167c): Volume V0 + 2N chambers with V_dead = 0 on one node sum to
//   V0/beta dp/dt + 2N ((-A x)/beta dp/dt - A dx/dt) = (V0 - 2N A x)/beta dp/dt - 2N A dx/dt = Q.
TEST(Chamber, Equation3167cStandVolumeWithZeroDeadVolume) {
  core::Fluid oil;
  oil.R = 0.005;
  const auto chamber = MakeComponent<hydraulic::Chamber>({{{"A", kA}, {"direction", -1.0}}, {}, {}}, oil);
  const double V0 = 4.44e-3, twoN = 8;
  for (double x : {0.0, -0.5e-3, -2e-3}) {
    const double p = 80e5, pdot = 1e6, xdot = -2e-3;
    const double node = V0 / oil.EffectiveBulkModulus(p) * pdot + twoN * Residual(chamber, {p, x}, {pdot, xdot})[0];
    const double Q = node;  // the flow into the node that balances it
    const double reduced = oil.EffectiveBulkModulus(p) / (V0 - twoN * kA * x) * (Q + twoN * kA * xdot);
    EXPECT_NEAR(reduced, pdot, 1e-9 * pdot) << "x = " << x;
  }
}

// direction is a whole number, -1 or +1 (shared by the piston and the chamber).
TEST(Piston, DirectionIsMinusOneOrPlusOne) {
  ExpectRejected<hydraulic::Piston>({{{"A", kA}, {"direction", 0.0}}, {}, {}},
                                    "components.c.params.direction: must be -1 or +1");
  ExpectRejected<hydraulic::Chamber>({{{"A", kA}, {"direction", 0.5}}, {}, {}},
                                     "components.c.params.direction: expected a whole number, got 0.5");
  ExpectRejected<hydraulic::Chamber>({{{"A", kA}, {"direction", 2.0}}, {}, {}},
                                     "components.c.params.direction: must lie in [-1, 1], got 2");
  ExpectRejected<hydraulic::Chamber>({{{"A", kA}, {"V_dead", -1e-6}}, {}, {}},
                                     "components.c.params.V_dead: must not be negative");
}

}  // namespace
}  // namespace hydromech
