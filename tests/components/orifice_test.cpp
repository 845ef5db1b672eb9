// Laminar-turbulent orifice (docs/hydraulic-laws.md, thesis 3.89-3.100, fig. 3.10) and the
// laminar restriction (Hagen-Poiseuille, 2.2).
#include "components/hydraulic/orifice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "components/hydraulic/laminar_restriction.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using hydraulic::OrificeFlow;

constexpr double kRho = 876.0, kMu = 46e-6 * 876.0;
constexpr double kPi = std::numbers::pi;

double Dh(double area) { return std::sqrt(4.0 * area / kPi); }

// (3.100): dQ/d(dp) at dp = 0 is pi delta^2 Dh^3 / (2 mu), the laminar law (3.97).
TEST(Orifice, TangentAtZeroIsEquation3100) {
  for (double area : {1e-8, 1e-6, 14.3e-6}) {
    for (double delta : {0.1, 0.137, 0.5}) {
      core::Jet dp(0.0);
      dp.d[0] = 1.0;
      const core::Jet q = OrificeFlow(dp, core::Jet(area), kRho, kMu, 0.63, delta);
      const double slope = kPi * delta * delta * std::pow(Dh(area), 3) / (2.0 * kMu);
      EXPECT_EQ(q.v, 0.0);
      EXPECT_NEAR(q.d[0], slope, 1e-12 * slope);
      // Both sides of zero approach the tangent: the Jacobian is continuous.
      const double h = 1e-7;  // Pa: the relative curvature term grows as h/delta^2
      EXPECT_NEAR(OrificeFlow(h, area, kRho, kMu, 0.63, delta) / h, slope, 1e-4 * slope);
      EXPECT_NEAR(OrificeFlow(-h, area, kRho, kMu, 0.63, delta) / -h, slope, 1e-4 * slope);
    }
  }
}

// Large dp: the turbulent orifice Q = Cd A sqrt(2 |dp| / rho) (3.89), approached from below.
TEST(Orifice, TurbulentLimit389) {
  const double area = 1e-6, Cd = 0.611, delta = 0.137;
  double previous = 0.0;
  for (double dp : {1e4, 1e5, 1e6, 1e7, 1e8, 1e9}) {
    const double turbulent = Cd * area * std::sqrt(2.0 * dp / kRho);
    const double ratio = OrificeFlow(dp, area, kRho, kMu, Cd, delta) / turbulent;
    EXPECT_LT(ratio, 1.0);
    EXPECT_GT(ratio, previous);
    previous = ratio;
    EXPECT_DOUBLE_EQ(OrificeFlow(-dp, area, kRho, kMu, Cd, delta), -OrificeFlow(dp, area, kRho, kMu, Cd, delta));
  }
  EXPECT_NEAR(previous, 1.0, 1e-3);
  // Relative deficit ~ k1 mu / sqrt(8 k2 rho Dh^2 dp): it falls as 1/sqrt(dp).
  const auto deficit = [&](double dp) {
    return 1.0 - OrificeFlow(dp, area, kRho, kMu, Cd, delta) / (Cd * area * std::sqrt(2.0 * dp / kRho));
  };
  EXPECT_NEAR(deficit(1e7) / deficit(1e9), 10.0, 0.2);
}

// The cancellation-free form equals the printed (3.99).
TEST(Orifice, PrintedForm399) {
  const double Cd = 0.63, delta = 0.1, k1 = 1.0 / (delta * delta), k2 = 1.0 / (Cd * Cd);
  for (double area : {1e-7, 1e-6}) {
    for (double dp : {1e3, 1e5, 35e5, 210e5}) {
      const double dh = Dh(area);
      const double q399 = kPi * dh / (8.0 * kRho * k2) * (-k1 * kMu + std::sqrt(kMu * kMu * k1 * k1 + 8.0 * k2 * kRho * dh * dh * dp));
      EXPECT_NEAR(OrificeFlow(dp, area, kRho, kMu, Cd, delta), q399, 1e-9 * q399);
    }
  }
}

// Fig. 3.10, sharp-edged orifice Cd = pi/(pi+2), delta = Cd/sqrt(20): the discharge
// coefficient 1/sqrt(xi) of the computed flow against sqrt(Re) follows xi = k1/Re + k2
// (3.98), rising as delta sqrt(Re) (3.95) at low Re to Cd (3.94) at high Re.
TEST(Orifice, DischargeCoefficientCurveOfFigure310) {
  const double Cd = kPi / (kPi + 2.0), delta = Cd / std::sqrt(20.0);
  EXPECT_NEAR(Cd, 0.611, 1e-3);
  EXPECT_NEAR(delta, 0.137, 1e-3);
  const double area = 1e-6, dh = Dh(area);
  double previous = 0.0;
  for (double dp = 1e-3; dp < 1e8; dp *= 1.5) {
    const double q = OrificeFlow(dp, area, kRho, kMu, Cd, delta);
    const double xi = 2.0 * area * area * dp / (kRho * q * q);  // (3.93)
    const double re = kRho * q * dh / (kMu * area);                 // (3.96)
    const double cd_eff = 1.0 / std::sqrt(xi);
    EXPECT_NEAR(cd_eff, 1.0 / std::sqrt(1.0 / (delta * delta * re) + 1.0 / (Cd * Cd)), 1e-9 * cd_eff) << "dp = " << dp;
    EXPECT_GT(cd_eff, previous);
    previous = cd_eff;
    if (re < 1e-2) {  // laminar asymptote
      EXPECT_NEAR(cd_eff, delta * std::sqrt(re), 1e-3 * cd_eff);
    }
    if (re > 5e3) {  // turbulent asymptote
      EXPECT_NEAR(cd_eff, Cd, 2.5e-3 * Cd);
    }
  }
  // The asymptotes cross at sqrt(Re) = Cd/delta = sqrt(20), where 1/sqrt(xi) = Cd/sqrt(2).
  const double re = 20.0;
  EXPECT_NEAR(1.0 / std::sqrt(1.0 / (delta * delta * re) + 1.0 / (Cd * Cd)), Cd / std::sqrt(2.0), 1e-12);
  // Right end of fig. 3.10, sqrt(Re) = 16: 1/sqrt(xi) = 0.5884 (about 96 % of Cd).
  EXPECT_NEAR(1.0 / std::sqrt(1.0 / (delta * delta * 256.0) + 1.0 / (Cd * Cd)), 0.5884, 1e-4);
}

std::string OrificeNetlist(const std::string& orifice_params, bool area_input) {
  return std::string(R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "35 bar"}},
      "o": {"type": "hydraulic.Orifice", "params": )") +
         orifice_params + R"(},
      "area": {"type": "signal.Constant", "params": {"k": "0.5 mm^2"}},
      "tank": {"type": "hydraulic.Tank", "params": {"p": "2 bar"}}},
    "connections": [["src.a", "o.a"], ["o.b", "tank.a"])" +
         (area_input ? R"(, ["area.y", "o.area"])" : "") + R"(],
    "simulation": {"t_end": 0.01, "output_interval": 0.01},
    "outputs": ["o.a.q"]})";
}

// Area, diameter or the signal input give the same flow for the same opening.
TEST(Orifice, AreaDiameterOrSignalInput) {
  const double area = 0.5e-6, want = OrificeFlow(33e5, area, kRho, kMu, 0.63, 0.1);
  char d[32];
  std::snprintf(d, sizeof d, "%.17g", std::sqrt(4.0 * area / kPi) * 1e3);
  for (const auto& [params, input] : std::vector<std::pair<std::string, bool>>{
           {R"({"A": "0.5 mm^2", "Cd": 0.63, "delta": 0.1})", false},
           {R"({"d": ")" + std::string(d) + R"( mm", "Cd": 0.63, "delta": 0.1})", false},
           {R"({"Cd": 0.63, "delta": 0.1})", true}}) {
    const auto net = testing::Load(OrificeNetlist(params, input));
    const auto tr = testing::Simulate(net, testing::OptionsOf(net));
    EXPECT_NEAR(tr[0].back(), want, 1e-6 * want) << params;
  }
}

TEST(Orifice, OpeningIsRequired) {
  try {
    testing::Load(OrificeNetlist(R"({"Cd": 0.63})", false));
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.o.params.A: give A, or d, or connect the input 'area'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(testing::Load(OrificeNetlist(R"({"A": 1e-6, "d": 1e-3})", false)), core::InputError);
  // The input is one of the alternatives, not an override of a parameter given beside it.
  try {
    testing::Load(OrificeNetlist(R"({"A": "7 mm^2"})", true));
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.o.params.A: give A, or d, or connect the input 'area', not "
                                         "both A and the connected input 'area'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(testing::Load(OrificeNetlist(R"({"A": 1e-6, "delta": 0})", false)), core::InputError);
}

// Hagen-Poiseuille (2.2): dp = 128 mu L q / (pi d^4).
TEST(LaminarRestriction, HagenPoiseuille22) {
  core::GivenValues v;
  v.reals = {{"L", 2.0}, {"d", 0.01}};
  const core::Parameters p =
      core::BuildParameters(hydraulic::LaminarRestriction::kDeclaration, "r", "components.r", v, core::Fluid{});
  const hydraulic::LaminarRestriction r(p);
  EXPECT_NEAR(r.conductance(), kPi * 1e-8 / (128.0 * kMu * 2.0), 1e-20);
  const double y[2] = {5e5, 1e5}, yp[2] = {0.0, 0.0};
  double f[2];
  r.EvalResidual(0.0, false, nullptr, y, yp, f);
  EXPECT_NEAR(f[0], 4e5 * kPi * 1e-8 / (128.0 * kMu * 2.0), 1e-18);
  EXPECT_EQ(f[1], -f[0]);
}

// G, or both L and d (declared alternatives).
TEST(LaminarRestriction, ConductanceOrPipe) {
  const auto error = [](const core::GivenValues& v) -> std::string {
    try {
      const hydraulic::LaminarRestriction r(
          core::BuildParameters(hydraulic::LaminarRestriction::kDeclaration, "r", "components.r", v, core::Fluid{}));
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(error({}).find("components.r.params.G: give G, or L and d"), std::string::npos) << error({});
  const core::GivenValues only_l{{{"L", 2.0}}, {}, {}};
  EXPECT_NE(error(only_l).find("components.r.params.d: needed together with L"), std::string::npos) << error(only_l);
  const core::GivenValues both{{{"G", 1e-11}, {"L", 2.0}, {"d", 0.01}}, {}, {}};
  EXPECT_NE(error(both).find("components.r.params.G: give G, or L and d, not both G and L and d"), std::string::npos)
      << error(both);
  const core::GivenValues no_length{{{"L", 0.0}, {"d", 0.01}}, {}, {}};
  EXPECT_NE(error(no_length).find("components.r.params.L: must be positive"), std::string::npos) << error(no_length);
}

}  // namespace
}  // namespace hydromech
