// Brake lining stress-strain law (thesis 3.142, 3.143) and its preload (3.159).
#include "components/mechanical/brake_lining.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "component_eval.hpp"

namespace hydromech {
namespace {

using mechanical::BrakeLining;
using testing::MakeComponent;
using testing::Residual;

constexpr double kE0 = 0.01e9, kEmax = 0.15e9, kTau = 0.08;  // table 4.3
constexpr double kArea = 0.300 * 0.2025, kTl = 0.025;

// (3.142) written independently, with expm1 for the small-strain cancellation.
double Sigma3142(double eps) {
  if (eps <= 0.0) return 0.0;
  return kE0 * eps + (kEmax - kE0) * (eps + kTau * std::expm1(-eps / kTau));
}

TEST(BrakeLining, Equation3142StressValues) {
  const auto lining = MakeComponent<BrakeLining>({});  // table 4.3 defaults
  for (double eps : {1e-4, 0.01, 0.03, 0.08, 0.2, 0.5}) {
    EXPECT_NEAR(lining.Stress(eps), Sigma3142(eps), 1e-9 * Sigma3142(eps)) << "eps = " << eps;
  }
  EXPECT_NEAR(lining.Stress(0.03), 997.640e3, 1.0);  // 0.3 MPa linear + 0.698 MPa progressive
  // Tangent modulus (3.143): E0 at contact, Emax at large strain.
  const auto modulus = [&](double eps) {
    core::Dual<1> e(eps);
    e.d[0] = 1.0;
    return lining.Stress(e).d[0];
  };
  EXPECT_NEAR(modulus(1e-9), kE0, 1e-6 * kE0);
  EXPECT_NEAR(modulus(2.0), kEmax, 1e-6 * kEmax);
  EXPECT_NEAR(modulus(0.05), kE0 + (kEmax - kE0) * (1.0 - std::exp(-0.05 / kTau)), 1e-9 * kEmax);
}

TEST(BrakeLining, Equation3142ZeroForceInTension) {
  const auto lining = MakeComponent<BrakeLining>({{{"F_pre", 75.6e3}}, {}, {}});
  EXPECT_EQ(lining.Stress(0.0), 0.0);
  EXPECT_EQ(lining.Stress(-0.01), 0.0);
  // Pulling the shoe (a) away from the disc (b) beyond the preload compression opens the gap.
  const double c0 = lining.preload() * kTl;
  const auto open = Residual(lining, {-c0 - 1e-4, 0.0, 0.0}, {});
  EXPECT_EQ(open[0], 0.0);
  EXPECT_EQ(open[1], 0.0);
  EXPECT_EQ(open[2], 0.0);  // output F = 0 (the signal slot holds 0)
  const auto closed = Residual(lining, {-c0 + 1e-4, 0.0, 0.0}, {});
  EXPECT_GT(closed[0], 0.0);
}

TEST(BrakeLining, Equation3159PreloadGivesFpre) {
  const auto lining = MakeComponent<BrakeLining>({{{"F_pre", 75.6e3}}, {}, {}});
  EXPECT_NEAR(kArea * Sigma3142(lining.preload()), 75.6e3, 1e-6);
  // Compression of about 0.86 mm of the 25 mm lining at the clamping force F0.
  EXPECT_NEAR(lining.preload() * kTl, 0.86e-3, 0.01e-3);
  // At zero flange displacement: pushes the shoe (a) towards -s with F_pre; output F = F_pre.
  const auto f = Residual(lining, {0.0, 0.0, 75.6e3}, {});
  EXPECT_NEAR(f[0], 75.6e3, 1e-6);
  EXPECT_NEAR(f[1], -75.6e3, 1e-6);
  EXPECT_NEAR(f[2], 0.0, 1e-6);
  // The strain follows the compression: eps = eps_pre + (s_a - s_b)/tl.
  EXPECT_NEAR(Residual(lining, {1e-4, 0.0, 0.0}, {})[0], kArea * Sigma3142(lining.preload() + 1e-4 / kTl), 1e-6);
  // A negative eps_pre is an initial gap.
  const auto gap = MakeComponent<BrakeLining>({{{"eps_pre", -0.004}}, {}, {}});
  EXPECT_EQ(Residual(gap, {0.09e-3, 0.0, 0.0}, {})[0], 0.0);
  EXPECT_GT(Residual(gap, {0.11e-3, 0.0, 0.0}, {})[0], 0.0);
}

}  // namespace
}  // namespace hydromech
