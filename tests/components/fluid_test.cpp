// The fluid models of core/fluid.hpp (docs/netlist-format.md "Fluids", thesis 3.17-3.49, 3.63) against
// direct evaluations of the printed equations, and the "fluids" section of a netlist.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "components/hydraulic/laminar_restriction.hpp"
#include "core/fluid.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using core::AirModel;
using core::Fluid;
using core::LiquidBulkModel;

constexpr double kBetaL = 1.8e9, kGamma = 1.4, kP0 = 101325.0;

Fluid Oil(AirModel air, double R, LiquidBulkModel liquid = LiquidBulkModel::kConstant) {
  Fluid f;
  f.air = air;
  f.R = R;
  f.liquid = liquid;
  return f;
}

// (3.49) typed out from the thesis.
double Eq349(double P, double R) {
  const double g = std::pow(1.0 + P / kP0, 1.0 / kGamma);
  return kBetaL * (R + g) / (R * kBetaL / (kGamma * (P + kP0)) + g);
}

// (3.48) typed out from the thesis.
double Eq348(double P, double R) {
  const double g = std::pow(1.0 + P / kP0, 1.0 / kGamma) * std::exp(-P / kBetaL);
  return kBetaL * (R + g) / (R * kBetaL / (kGamma * (P + kP0)) + g);
}

// (3.47) with Vg (3.44), Vl (3.46), beta_g (3.43) substituted literally, per unit Vl0.
double Eq347(double P, double R) {
  const double vg = R * std::pow(kP0 / (kP0 + P), 1.0 / kGamma);
  const double vl = std::exp(-P / kBetaL);
  const double beta_g = kGamma * (P + kP0);
  return kBetaL * (vg + vl) / (vg + vl + kBetaL / beta_g * vg);
}

TEST(Fluid, ZeroAirGivesTheLiquidModulus) {
  for (AirModel air : {AirModel::kNone, AirModel::kCho, AirModel::kChoExp}) {
    for (double p : {0.0, 1e5, 5e6, 30e6}) {
      EXPECT_EQ(Oil(air, 0.0).EffectiveBulkModulus(p), kBetaL);
      const Fluid tangent = Oil(air, 0.0, LiquidBulkModel::kTangent);
      EXPECT_EQ(tangent.EffectiveBulkModulus(p), tangent.LiquidBulkModulus(p));
    }
  }
  // With air but the model "none", the air fraction is ignored.
  EXPECT_EQ(Oil(AirModel::kNone, 0.01).EffectiveBulkModulus(1e5), kBetaL);
}

TEST(Fluid, LargePressureTendsToTheLiquidModulus) {
  for (AirModel air : {AirModel::kCho, AirModel::kChoExp}) {
    const Fluid f = Oil(air, 0.01);
    double previous = 1.0;
    for (double p : {1e6, 1e7, 1e8, 1e9}) {
      const double gap = std::abs(f.EffectiveBulkModulus(p) / kBetaL - 1.0);
      EXPECT_LT(gap, previous) << "p = " << p;
      previous = gap;
    }
    EXPECT_LT(previous, 1e-5);  // at 1 GPa: 4.0e-6 (3.49), 7.0e-6 (3.48)
    EXPECT_NEAR(f.EffectiveBulkModulus(1e8) / kBetaL, 1.0, 1e-3);  // 8.6e-4, 9.1e-4
  }
}

// Fig. 3.5: (3.49) for R = 0.1, 0.5, 1.0 % over 0 - 5 MPa; (3.48) alike.
TEST(Fluid, Equations348And349OverFigure35Range) {
  for (double R : {0.001, 0.005, 0.01}) {
    const Fluid cho = Oil(AirModel::kCho, R), cho_exp = Oil(AirModel::kChoExp, R);
    for (int i = 0; i <= 100; ++i) {
      const double p = 5e6 * i / 100.0;
      EXPECT_NEAR(cho.EffectiveBulkModulus(p), Eq349(p, R), 1e-13 * Eq349(p, R)) << "R = " << R << ", p = " << p;
      EXPECT_NEAR(cho_exp.EffectiveBulkModulus(p), Eq348(p, R), 1e-13 * Eq348(p, R)) << "R = " << R << ", p = " << p;
      // e^(-P/beta_l) ~ 1: the two differ by less than P/beta_l relative (3.49 from 3.48).
      EXPECT_NEAR(Eq348(p, R) / Eq349(p, R), 1.0, p / kBetaL + 1e-15);
    }
  }
  // Spot values: at 0 bar R = 0.5 % softens the oil to 28 MPa; at 5 MPa R = 0.1 % gives 1.773 GPa.
  EXPECT_NEAR(Oil(AirModel::kCho, 0.005).EffectiveBulkModulus(0.0), 28.0704e6, 100.0);
  EXPECT_NEAR(Oil(AirModel::kCho, 0.001).EffectiveBulkModulus(5e6), 1.772916e9, 1e3);
}

// The printed (3.48) drops an R * 1 of the literal substitution into (3.47): bounded by beta_g/beta_l.
TEST(Fluid, PrintedFormIsWithinBetaGOverBetaLOfEquation347) {
  for (double R : {0.001, 0.005, 0.01}) {
    for (int i = 0; i <= 50; ++i) {
      const double p = 5e6 * i / 50.0;
      const double bound = kGamma * (p + kP0) / kBetaL;
      const double rel = Eq348(p, R) / Eq347(p, R) - 1.0;
      EXPECT_GE(rel, 0.0);
      EXPECT_LE(rel, bound) << "R = " << R << ", p = " << p;
    }
  }
}

// Fig. 3.3: the secant modulus (3.17) and the tangent moduli derived from it by
// differentiating the strain law (3.21), with engineering (3.23) and true strain (3.28).
TEST(Fluid, LiquidModelsFromTheSecantLaw) {
  const double K0 = 1.8e9, m = 5.6;
  const auto strain = [&](double P) { return P / (K0 + m * P); };         // (3.21)
  const auto volume = [&](double P) { return 1.0 - strain(P); };          // V/V0 (3.22)
  for (double P : {0.0, 5e6, 20e6, 40e6}) {
    const double h = 1e3;
    const double tangent = 2.0 * h / (strain(P + h) - strain(P - h));     // dP/d eps
    const double true_strain = -volume(P) * 2.0 * h / (volume(P + h) - volume(P - h));  // -V dP/dV (3.26)
    EXPECT_NEAR(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kSecant).LiquidBulkModulus(P), K0 + m * P, 1e-6);
    EXPECT_NEAR(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kTangent).LiquidBulkModulus(P), tangent, 1e-6 * tangent);
    EXPECT_NEAR(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kTangentTrueStrain).LiquidBulkModulus(P), true_strain,
                1e-6 * true_strain);
  }
  // Fig. 3.3 at 40 MPa: K = 2.024 GPa < true-strain 2.231 GPa < engineering 2.276 GPa.
  EXPECT_NEAR(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kTangent).LiquidBulkModulus(40e6), 2.275876e9, 1e3);
  EXPECT_NEAR(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kTangentTrueStrain).LiquidBulkModulus(40e6), 2.230898e9, 1e3);
  // Relative liquid volume: (3.46) for a constant modulus, (3.22) for the secant law.
  EXPECT_DOUBLE_EQ(Oil(AirModel::kNone, 0.0).LiquidVolumeRatio(9e6), std::exp(-9e6 / kBetaL));
  EXPECT_DOUBLE_EQ(Oil(AirModel::kNone, 0.0, LiquidBulkModel::kSecant).LiquidVolumeRatio(9e6), volume(9e6));
}

TEST(Fluid, JetDerivativeOfTheEffectiveModulus) {
  for (LiquidBulkModel liquid : {LiquidBulkModel::kConstant, LiquidBulkModel::kSecant, LiquidBulkModel::kTangent,
                                 LiquidBulkModel::kTangentTrueStrain}) {
    for (AirModel air : {AirModel::kCho, AirModel::kChoExp}) {
      const Fluid f = Oil(air, 0.005, liquid);
      for (double p : {-5e4, 0.0, 3e5, 4e6, 2e7}) {
        core::Jet jp(p);
        jp.d[0] = 1.0;
        const core::Jet b = f.EffectiveBulkModulus(jp);
        const double h = 1.0;
        const double fd = (f.EffectiveBulkModulus(p + h) - f.EffectiveBulkModulus(p - h)) / (2.0 * h);
        EXPECT_DOUBLE_EQ(b.v, f.EffectiveBulkModulus(p));
        EXPECT_NEAR(b.d[0], fd, 1e-5 * std::abs(fd) + 1e-3);
      }
    }
  }
}

// (3.63) with the two viscosities of the thesis: 46 cSt at 40 C, 6.8 cSt at 100 C.
TEST(Fluid, ViscosityTemperatureDependence363) {
  Fluid f;
  f.lambda = std::log(46.0 / 6.8) / 60.0;  // 0.0319 1/K
  EXPECT_NEAR(f.Mu(), 46e-6 * 876.0, 1e-15);
  f.T = 373.15;
  EXPECT_NEAR(f.Mu(), 6.8e-6 * 876.0, 1e-12 * 6.8e-6 * 876.0);
  f.T = 293.15;  // colder is more viscous
  EXPECT_GT(f.Mu(), 46e-6 * 876.0);
}

std::string FluidNetlist(const std::string& fluid) {
  return R"({"fluids": {"oil": )" + fluid + R"(},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
      "r": {"type": "hydraulic.LaminarRestriction", "params": {"L": "2 m", "d": "10 mm"}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"]]})";
}

// The loader's "fluids" entry reaches the components: viscosity at T (3.63) in the
// laminar conductance, liquid and air models in the volume's capacitance V/beta_e.
TEST(FluidNetlist, ModelsReachTheComponents) {
  const auto net = testing::Load(FluidNetlist(
      R"({"rho": 870, "nu": "46 cSt", "lambda": 0.0319, "T0": "313.15 K", "T": "373.15 K", "K0": "1.6 GPa", "m": 5.6,
          "liquid": "tangent_true_strain", "R": "0.5 %", "air": "cho_exp"})"));
  Fluid expected;
  expected.rho = 870;
  expected.lambda = 0.0319;
  expected.T = 373.15;
  expected.K0 = 1.6e9;
  expected.liquid = LiquidBulkModel::kTangentTrueStrain;
  expected.R = 0.005;
  expected.air = AirModel::kChoExp;
  const auto& r = dynamic_cast<const hydraulic::LaminarRestriction&>(net.network->component(net.network->FindInstance("r")));
  // (3.63) by hand: mu = rho nu0 exp(-lambda (T - T0)), 60 K above T0; then the pipe's
  // Hagen-Poiseuille conductance pi d^4 / (128 mu L) with d = 1 cm, L = 2 m.
  const double mu = 870.0 * 46e-6 * std::exp(-0.0319 * 60.0);
  const double G = 3.14159265358979323846 * 1e-8 / (128.0 * mu * 2.0);
  EXPECT_NEAR(r.conductance(), G, 1e-12 * G);
  // Volume residual: through = V / beta_e(p) * p'. EffectiveBulkModulus itself is checked
  // against (3.47)-(3.49) above; here the oracle is that the netlist's keys reach the volume.
  const core::ComponentBase& vol = net.network->component(net.network->FindInstance("vol"));
  for (double p : {0.0, 2e5, 3e6}) {
    const double y[1] = {p}, yp[1] = {1e5};
    double f[1];
    vol.EvalResidual(0.0, false, nullptr, y, yp, f);
    const double want = 1e-3 / expected.EffectiveBulkModulus(p) * 1e5;
    EXPECT_NEAR(f[0], want, 1e-12 * want) << "p = " << p;
  }
}

TEST(FluidNetlist, RejectsInadmissibleValuesNamingTheKey) {
  const auto message = [](const std::string& fluid) {
    try {
      testing::Load(FluidNetlist(fluid));
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"R": -0.01})").find("fluids.oil.R: must be >= 0"), std::string::npos) << message(R"({"R": -0.01})");
  EXPECT_NE(message(R"({"K0": 0})").find("fluids.oil.K0"), std::string::npos);
  EXPECT_NE(message(R"({"gamma": 0})").find("fluids.oil.gamma"), std::string::npos);
  EXPECT_NE(message(R"({"T": 0})").find("fluids.oil.T:"), std::string::npos);
  EXPECT_NE(message(R"({"liquid": "linear"})").find("fluids.oil.liquid"), std::string::npos);
}

}  // namespace
}  // namespace hydromech
