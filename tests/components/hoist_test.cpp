// The friction hoist at component level: rope stiffness n EA / u, the slack rope, the
// Euler-Eytelwein margin, the conveyance's weight and the rigid hoist of the spec's
// double-skip example (J_eq = 9.3e5 kg m^2, T1/T2 = 2.0 at a 1.5 m/s^2 lowering stop).
#include <gtest/gtest.h>

#include <cmath>

#include "component_eval.hpp"
#include "components/hoist/conveyance.hpp"
#include "components/hoist/pulley.hpp"
#include "components/hoist/rigid_hoist.hpp"
#include "components/hoist/rope.hpp"

namespace hydromech {
namespace {

using testing::MakeComponent;
using testing::Residual;
constexpr double kG = 9.81;

// Locals of a Rope: top, bottom, T, v_top, v_bottom.
hoist::Rope SpecRope() {
  return MakeComponent<hoist::Rope>({{{"n", 6}, {"EA", 7.5e7}, {"m", 6.5}, {"L0", 1000.0}, {"c", 0.0}}, {}, {}});
}

TEST(HoistRope, StiffnessFollowsTheHangingLength) {
  const auto rope = SpecRope();
  const double nEA = 6 * 7.5e7, W = 6 * 6.5 * kG;
  EXPECT_NEAR(rope.Stiffness(1000.0), nEA / 1000.0, 1e-9);
  // At s_top = 0: u = L0, T = n EA e / L0 at the bottom; the top carries T and the weight.
  std::vector<double> f = Residual(rope, {0.0, 0.01});
  EXPECT_NEAR(f[rope.kBottom.index], nEA * 0.01 / 1000.0, 1e-9);
  EXPECT_NEAR(f[rope.kTop.index], -nEA * 0.01 / 1000.0 - W * 1000.0, 1e-6);
  EXPECT_NEAR(f[rope.kTOut.index], -nEA * 0.01 / 1000.0, 1e-9);
  // 100 m paid out over the pulley: u = 1100 m, the same stretch pulls less.
  f = Residual(rope, {100.0, 100.01});
  EXPECT_NEAR(f[rope.kBottom.index], nEA * 0.01 / 1100.0, 1e-6);  // 100.01 - 100 rounds
  EXPECT_NEAR(f[rope.kTop.index], -nEA * 0.01 / 1100.0 - W * 1100.0, 1e-6);
}

TEST(HoistRope, DampingFromTheHangingMass) {
  const auto rope = MakeComponent<hoist::Rope>(
      {{{"n", 6}, {"EA", 7.5e7}, {"m", 6.5}, {"L0", 1000.0}, {"M", 55e3}, {"zeta", 0.1}}, {}, {}});
  const double k = 6 * 7.5e7 / 1000.0, c = 2 * 0.1 * std::sqrt(k * 55e3);
  // e = 0.01 m stretching at 0.2 m/s (v_bottom - v_top).
  const std::vector<double> f = Residual(rope, {0.0, 0.01, 0.0, 0.0, 0.2});
  EXPECT_NEAR(f[rope.kBottom.index], k * 0.01 + c * 0.2, 1e-9 * k);
}

TEST(HoistRope, SlackRopeCarriesNoTension) {
  const auto rope = SpecRope();
  const std::vector<double> f = Residual(rope, {0.0, -0.01, 0.0, 0.0, -0.5});
  EXPECT_EQ(f[rope.kBottom.index], 0.0);
  EXPECT_EQ(f[rope.kTOut.index], 0.0);
  EXPECT_NEAR(f[rope.kTop.index], -6 * 6.5 * kG * 1000.0, 1e-6);  // only its own weight
}

TEST(HoistRope, LumpedEndMassesAtTheReferenceLength) {
  const auto rope = SpecRope();
  // dv/dt = 1 m/s^2 at both ends, e = 0: each end carries n m L0 / 2 = 19.5 t.
  const std::vector<double> f = Residual(rope, {0.0, 0.0}, {0.0, 0.0, 0.0, 1.0, 1.0});
  EXPECT_NEAR(f[rope.kBottom.index], 19.5e3, 1e-6);
  EXPECT_NEAR(f[rope.kTop.index], 19.5e3 - 6 * 6.5 * kG * 1000.0, 1e-6);
}

// Locals of a Pulley: hub, side1, side2, T1, T2, margin, w, omega, T1_rim, T2_rim.
TEST(HoistPulley, EulerEytelweinMargin) {
  const auto pulley = MakeComponent<hoist::Pulley>({{{"J", 3e5}, {"r", 2.0}}, {}, {}});
  EXPECT_NEAR(pulley.euler(), 2.193, 1e-3);  // exp(0.25 pi), 2.19 as in docs/plant.md
  const auto margin = [&](double t1, double t2) {
    return -Residual(pulley, {0, 0, 0, 0, 0, 0, 0, 0, t1, t2})[pulley.kMargin.index];
  };
  EXPECT_NEAR(margin(2e5, 1e5), std::exp(0.25 * M_PI) - 2.0, 1e-12);
  EXPECT_NEAR(margin(1e5, 2e5), std::exp(0.25 * M_PI) - 2.0, 1e-12);  // either side high
  EXPECT_NEAR(margin(1e5, 1e5), std::exp(0.25 * M_PI) - 1.0, 1e-12);
  EXPECT_NEAR(margin(2.5e5, 1e5), std::exp(0.25 * M_PI) - 2.5, 1e-12);  // slipping: negative
  EXPECT_NEAR(margin(1e5, -50.0), std::exp(0.25 * M_PI) - 1e5, 1e-6);  // slack side: floored at 1 N
}

TEST(HoistPulley, RopeForcesTurnTheRimAndFollowIt) {
  const auto pulley = MakeComponent<hoist::Pulley>({{{"J", 3e5}, {"r", 2.0}}, {}, {}});
  // T1 = 2e5, T2 = 1e5 at rest: through(hub) = J w' - r (T1 - T2); the sides take T1, T2.
  std::vector<double> f = Residual(pulley, {0, 0, 0, 0, 0, 0, 0, 0, 2e5, 1e5}, {0, 0, 0, 0, 0, 0, 0, 0.5});
  EXPECT_NEAR(f[pulley.kHub.index], 3e5 * 0.5 - 2.0 * 1e5, 1e-9);
  EXPECT_EQ(f[pulley.kSide1.index], 2e5);
  EXPECT_EQ(f[pulley.kSide2.index], 1e5);
  // Rim speeds +-r w: consistent at ds1/dt = 12, ds2/dt = -12 with w = 6.
  f = Residual(pulley, {0, 0, 0, 0, 0, 0, 0, 6.0}, {6.0, 12.0, -12.0});
  EXPECT_EQ(f[pulley.kT1.index + pulley.num_ports()], 0.0);
  EXPECT_EQ(f[pulley.kT2.index + pulley.num_ports()], 0.0);
  EXPECT_EQ(f[pulley.kW.index + pulley.num_ports()], 0.0);
}

TEST(HoistConveyance, WeightOfSkipAndPayload) {
  const auto skip = MakeComponent<hoist::Conveyance>({{{"M", 25e3}, {"payload", 30e3}}, {}, {}});
  EXPECT_NEAR(Residual(skip, {0.0, 12.0}, {12.0, 0.0})[0], -55e3 * kG, 1e-9);  // the rope holds it
  EXPECT_NEAR(Residual(skip, {0.0, 12.0}, {12.0, 1.5})[0], 55e3 * (1.5 - kG), 1e-9);
}

// The example double-skip hoist with skip 1 loaded at the top (L1 = 0, L2 = 1000 m, the
// loop depth H = 1000 m, balanced tail ropes): J_eq = 3e5 + 2^2 (25 + 25 + 30 + 39 + 39) t
// = 9.32e5 kg m^2; lowering stop at a = 1.5 m/s^2 (side 1 down, decelerating):
// T1/T2 = 94 t (g + a) / (64 t (g - a)) = 2.0, margin exp(pi/4) - 2.0 = 0.19.
TEST(HoistRigid, SpecExampleInertiaAndTensions) {
  const auto hoist = MakeComponent<hoist::RigidHoist>({{{"J", 3e5},
                                                         {"r", 2.0},
                                                         {"M1", 55e3},
                                                         {"M2", 25e3},
                                                         {"n_h", 6},
                                                         {"m_h", 6.5},
                                                         {"n_t", 6},
                                                         {"m_t", 6.5},
                                                         {"L1_0", 0.0},
                                                         {"L2_0", 1000.0},
                                                         {"H", 1000.0}},
                                                        {},
                                                        {}});
  EXPECT_NEAR(hoist.J_eq(), 9.32e5, 1.0);
  const double a = 1.5, T1 = 94e3 * (kG + a), T2 = 64e3 * (kG - a);
  // Locals: hub, T1, T2, margin, w, z1, omega; dw/dt = -a / r.
  const std::vector<double> f = Residual(hoist, {0, 0, 0, 0, 0, 0, 6.0}, {6.0, 0, 0, 0, 0, 0, -a / 2.0});
  EXPECT_NEAR(-f[hoist.kT1.index], T1, 1e-6);
  EXPECT_NEAR(-f[hoist.kT2.index], T2, 1e-6);
  EXPECT_NEAR(T1 / T2, 2.0, 0.01);
  EXPECT_NEAR(-f[hoist.kMargin.index], std::exp(0.25 * M_PI) - T1 / T2, 1e-12);
  // Balanced: the gravity torque g r (M1 - M2) whatever the position.
  EXPECT_NEAR(f[hoist.kHub.index], 9.32e5 * (-a / 2.0) - kG * 2.0 * 30e3, 1e-3);
  const std::vector<double> g = Residual(hoist, {100.0, 0, 0, 0, 0, 0, 6.0}, {6.0, 0, 0, 0, 0, 0, -a / 2.0});
  EXPECT_NEAR(g[hoist.kHub.index], f[hoist.kHub.index], 1e-3);
  EXPECT_NEAR(-g[hoist.kZ1.index], 200.0, 1e-12);  // z1 = L1_0 + r phi
}

TEST(HoistRigid, RejectsAConveyanceBelowTheLoop) {
  testing::ExpectRejected<hoist::RigidHoist>(
      {{{"J", 3e5}, {"r", 2.0}, {"M1", 1.0}, {"M2", 1.0}, {"m_h", 6.5}, {"L1_0", 0.0}, {"L2_0", 1100.0}, {"H", 1000.0}},
       {},
       {}},
      "components.c.params.L2_0: must not exceed the tail loop depth H");
}

}  // namespace
}  // namespace hydromech
