// Transmission-line mathematics and the modal line component against the
// reference numbers of docs/transmission-lines.md (sections 1.3.1, 1.5.3,
// 1.6.4, 1.7.3, 1.7.4, 1.10.1, 1.10.4). The network-level verification
// (poles, frequency response, step, DC, passivity, structure) is in
// tests/solvers/transmission_line_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "components/hydraulic/line_math.hpp"
#include "components/hydraulic/lumped_line.hpp"
#include "components/hydraulic/modal_line.hpp"
#include "components/register.hpp"

namespace hydromech {
namespace {

using hydraulic::line::Complex;
using hydraulic::line::ExactLine;
using hydraulic::line::Friction;
using hydraulic::line::LineConstants;

constexpr double kPi = std::numbers::pi;

// The test line of 1.10.1.
LineConstants TestLine() { return LineConstants::Make(10.0, 5e-3, 870.0, 4.6e-5, 1.5e9); }

void ExpectComplexNear(Complex got, Complex want, double rel, const std::string& what) {
  EXPECT_LE(std::abs(got - want), rel * std::abs(want)) << what << ": got " << got << ", want " << want;
}

TEST(LineMath, DerivedValuesOfTheTestLine1101) {
  const LineConstants k = TestLine();
  EXPECT_NEAR(k.c, 1313.064, 1e-3);
  EXPECT_NEAR(k.T, 7.6158e-3, 1e-7);
  EXPECT_NEAR(k.Dn, 0.014013, 1e-6);
  EXPECT_NEAR(k.Z0 / 1.45451e10, 1.0, 1e-5);
  EXPECT_NEAR(k.R / 1.63056e9, 1.0, 1e-5);
  EXPECT_NEAR(k.C / 5.23599e-13, 1.0, 1e-5);
  EXPECT_NEAR(k.I / 1.10772e8, 1.0, 1e-5);
  EXPECT_NEAR(k.wv, 1.84, 1e-12);
  // Identities of 1.1.
  EXPECT_NEAR(k.T * k.T, k.C * k.I, 1e-12 * k.T * k.T);
  EXPECT_NEAR(k.R / k.I, 8.0 * k.wv, 1e-12 * k.R / k.I);
  EXPECT_NEAR(k.R / k.Z0, 8.0 * k.Dn, 1e-12);
}

TEST(LineMath, BesselNValuesTable131) {
  const std::pair<Complex, Complex> table[] = {
      {0.01, 801.3332639120285},
      {1.0, 9.326612235221068},
      {Complex(0, 10), Complex(1.3129484181299746, -0.8620471712700908)},
      {Complex(0, 100), Complex(1.138378097166603, -0.1740614749463447)},
      {Complex(0, 1000), Complex(1.044633709464754, -0.04780516806588198)},
      {Complex(-3, 40), Complex(1.1953261672345126, -0.3147366349544787)},
  };
  for (const auto& [s, n] : table) ExpectComplexNear(hydraulic::line::BesselN(s), n, 1e-13, "N(s_bar)");
  // Small s_bar: N = 8/s + 4/3 - s/144.
  const double s = 1e-3;
  EXPECT_NEAR(hydraulic::line::BesselN(s).real(), 8.0 / s + 4.0 / 3.0 - s / 144.0, 1e-9);
}

TEST(LineMath, BesselNAsymptoticSeriesJoinsTheRecurrence) {
  // Algorithm B (|z| > 60) against algorithm A just inside its range, and dN/dz against differences.
  for (double arg : {0.3, 0.785, 1.2, 1.5}) {
    const Complex z_in = std::polar(59.999, arg), z_out = std::polar(60.001, arg);
    ExpectComplexNear(hydraulic::line::BesselNOfZ(z_out), hydraulic::line::BesselNOfZ(z_in), 5e-5, "across |z| = 60");
    for (double r : {3.0, 30.0, 100.0}) {
      const Complex z = std::polar(r, arg), h = 1e-6 * r;
      Complex dN;
      hydraulic::line::BesselNOfZ(z, &dN);
      const Complex fd = (hydraulic::line::BesselNOfZ(z + h) - hydraulic::line::BesselNOfZ(z - h)) / (2.0 * h);
      ExpectComplexNear(dN, fd, 1e-6, "dN/dz");
    }
  }
}

TEST(LineMath, StaticCorrectionConstantsTable153) {
  struct Row {
    int N;
    double g, h, hz, cy;
  };
  const Row rows[] = {{1, 1.273240, 0.810569, 0.810569, 0.202642},
                      {2, 0.848826, 0.900633, 0.810569, 0.253303},
                      {4, 0.921583, 0.949598, 0.900633, 0.288484},
                      {8, 0.960364, 0.974703, 0.949598, 0.309520},
                      {16, 0.980125, 0.987339, 0.974703, 0.321056}};
  for (const Row& r : rows) {
    EXPECT_NEAR(hydraulic::line::SumG(r.N), r.g, 1e-6) << "N = " << r.N;
    EXPECT_NEAR(hydraulic::line::SumH(r.N), r.h, 1e-6) << "N = " << r.N;
    EXPECT_NEAR(hydraulic::line::SumHZ(r.N), r.hz, 1e-6) << "N = " << r.N;
    EXPECT_NEAR(hydraulic::line::SumCY(r.N), r.cy, 1e-6) << "N = " << r.N;
  }
}

TEST(LineMath, DissipativePolesAndRLMatchUniversalTable164) {
  struct Row {
    double Omega;
    Complex s;
    double zeta, rho, a_bar;
  };
  const Row rows[] = {
      {5, {-2.95811, 3.06435}, 0.69452, 1.8549, 44.755},
      {10, {-3.14606, 7.96488}, 0.36737, 1.8767, 45.993},
      {20, {-3.75162, 17.00929}, 0.21539, 1.9698, 51.048},
      {50, {-5.55057, 45.05874}, 0.12226, 2.5253, 80.310},
      {100, {-7.60643, 92.96953}, 0.08154, 3.4569, 136.95},
      {200, {-10.52500, 190.02756}, 0.05530, 4.8634, 247.85},
      {500, {-16.32719, 484.20544}, 0.03370, 7.7239, 570.52},
      {1000, {-22.87186, 977.65100}, 0.02339, 10.977, 1096.5},
      {3000, {-39.23629, 2961.27679}, 0.01325, 19.142, 3161.7},
      {1e4, {-71.21421, 9929.29291}, 0.00717, 35.120, 10289},
      {1e5, {-224.10792, 99776.39433}, 0.00225, 111.56, 100901},
  };
  for (const Row& r : rows) {
    const Complex s = hydraulic::line::DissipativePole(r.Omega);
    EXPECT_NEAR(s.real(), r.s.real(), 1e-5 * std::max(1.0, std::abs(r.s.real()))) << "Omega = " << r.Omega;
    EXPECT_NEAR(s.imag(), r.s.imag(), 1e-5 * std::max(1.0, std::abs(r.s.imag()))) << "Omega = " << r.Omega;
    // The pole equation itself: s^2 N(s) + Omega^2 = 0.
    EXPECT_LE(std::abs(s * s * hydraulic::line::BesselN(s) + r.Omega * r.Omega), 1e-9 * r.Omega * r.Omega);
    EXPECT_NEAR(-s.real() / std::abs(s), r.zeta, 1e-5) << "Omega = " << r.Omega;
    // The R-L match (1.7.3); below Omega = 8 the Pade fallback (2, 48) is used instead.
    const hydraulic::line::RLMatch m = hydraulic::line::MatchRL(r.Omega);
    if (r.Omega < 8.0) {
      EXPECT_TRUE(m.fallback);
      EXPECT_EQ(m.rho, 2.0);
      EXPECT_EQ(m.a_bar, 48.0);
    } else {
      EXPECT_FALSE(m.fallback);
      EXPECT_NEAR(m.rho / r.rho, 1.0, 1e-4) << "Omega = " << r.Omega;
      EXPECT_NEAR(m.a_bar / r.a_bar, 1.0, 1e-4) << "Omega = " << r.Omega;
      // Self-check: the matched mode s^2 + 8 s + 8 rho s^2 / (s + a) + Omega^2 vanishes at the exact pole.
      const Complex resid = s * s + 8.0 * s + 8.0 * m.rho * s * s / (s + m.a_bar) + r.Omega * r.Omega;
      EXPECT_LE(std::abs(resid), 1e-8 * r.Omega * r.Omega);
    }
  }
  // Omega = 3: the dominant root is real (an overdamped mode).
  EXPECT_TRUE(hydraulic::line::MatchRL(3.0).fallback);
}

TEST(LineMath, ExactTransferFunctionsTable1104) {
  ExactLine diss{TestLine(), Friction::kDissipative};
  ExactLine lf{TestLine(), Friction::kLinear};
  struct Row {
    double f;
    Complex inv_cosh, zc_tanh, tanh_zc, inv_cosh_lf;
  };
  const Row rows[] = {
      {5, {1.03770, -0.01697}, {2.03860e9, 4.56152e9}, {1.85663e-13, 1.68624e-11}, {1.02916, -0.01407}},
      {20, {1.90752, -0.31251}, {8.15964e9, 2.52533e10}, {1.33110e-11, 1.04920e-10}, {1.72663, -0.13747}},
      {30, {2.47238, -7.89534}, {1.26546e11, 2.88919e10}, {4.96740e-10, 1.95097e-10}, {6.36970, -2.64041}},
      {60, {-0.99580, -0.02010}, {2.30675e9, -2.06101e9}, {1.07400e-11, -7.75544e-12}, {-1.03571, -0.01604}},
      {100, {2.49181, 1.86183}, {2.82048e10, -3.68856e10}, {1.35940e-10, -1.51194e-10}, {8.62826, 6.59954}},
  };
  for (const Row& r : rows) {
    const Complex s(0.0, 2.0 * kPi * r.f);
    const std::string at = " at " + std::to_string(r.f) + " Hz";
    ExpectComplexNear(diss.InvCosh(s), r.inv_cosh, 2e-5, "1/cosh" + at);
    ExpectComplexNear(diss.ZcTanh(s), r.zc_tanh, 2e-5, "Zc tanh" + at);
    ExpectComplexNear(diss.TanhOverZc(s), r.tanh_zc, 2e-5, "tanh/Zc" + at);
    ExpectComplexNear(lf.InvCosh(s), r.inv_cosh_lf, 2e-5, "1/cosh (LF)" + at);
  }
  const Complex s30(0.0, 2.0 * kPi * 30.0);
  ExpectComplexNear(diss.Gamma(s30), {0.115166, 1.534907}, 1e-5, "Gamma at 30 Hz");
  ExpectComplexNear(diss.Zc(s30), {1.55519e10, -1.16687e9}, 1e-5, "Zc at 30 Hz");
  ExpectComplexNear(diss.N(s30), {1.136795, -0.171556}, 1e-5, "N at 30 Hz");
  ExpectComplexNear(lf.Gamma(s30), {0.056009, 1.436632}, 1e-5, "Gamma (LF) at 30 Hz");
}

std::unique_ptr<core::ComponentBase> Make(const std::string& type, const core::GivenValues& v) {
  const core::Registry::Entry* e = DefaultRegistry().Find(type);
  return e->create(core::BuildParameters(*e->declaration, "line", "components.line", v));
}

core::GivenValues TestLineValues(const std::string& form, const std::string& friction, double N) {
  core::GivenValues v;
  v.reals = {{"L", 10.0}, {"r", 5e-3}, {"rho", 870.0}, {"nu", 4.6e-5}, {"beta", 1.5e9}, {"N", N}};
  v.texts = {{"form", form}, {"friction", friction}};
  return v;
}

TEST(ModalLine, RLFrictionOfTheTestLineTable173) {
  const auto c = Make("hydraulic.ModalLine", TestLineValues("PQ", "dissipative", 4));
  const auto& line = dynamic_cast<const hydraulic::ModalLine&>(*c);
  const double rho[] = {3.6530, 6.3181, 8.1843, 9.7072};
  const double a[] = {276.99, 727.97, 1167.8, 1602.6};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(line.friction_resistance()[k] / line.constants().R, rho[k], 1e-4) << "mode " << k + 1;
    EXPECT_NEAR(line.friction_rate()[k] / a[k], 1.0, 1e-4) << "mode " << k + 1;
  }
  EXPECT_NEAR(line.g_correction(), 1.0 - 0.921583, 1e-6);
  EXPECT_NEAR(line.h_correction(), 1.0 - 0.949598, 1e-6);
  EXPECT_EQ(c->num_vars(), 1 + 3 * 4);
}

// The start values are a steady state (1.7.4): every residual is zero with y' = 0, the
// flow into a is q0 and out of b is q0, and p_a - p_b = R q0 exactly with the static correction.
TEST(ModalLine, SteadyStartStateSection174) {
  for (const char* type : {"hydraulic.ModalLine", "hydraulic.LumpedLine"}) {
    for (const std::string form : {"PQ", "QP", "PP", "QQ"}) {
      for (const std::string friction : {"lossless", "linear", "dissipative"}) {
        if (std::string(type) == "hydraulic.LumpedLine" && friction != "linear") continue;
        core::GivenValues v = TestLineValues(form, friction, 6);
        if (std::string(type) == "hydraulic.LumpedLine") v.texts.erase("friction");
        v.reals["p0"] = 80e5;
        v.reals["q0"] = 2e-5;
        const auto c = Make(type, v);
        const int n = c->num_locals();
        std::vector<double> y(n, std::nan("")), yp(n, std::nan("")), f(n);
        c->StartInto(y.data(), yp.data());
        SCOPED_TRACE(std::string(type) + " " + form + " " + friction);
        for (int r = 2; r < n; ++r) EXPECT_EQ(yp[r], 0.0) << "start derivative of " << c->vars()[r - 2].name;
        for (int port : {0, 1}) {
          if (std::isnan(yp[port])) yp[port] = 0.0;  // no opinion on p': the network's default
        }
        c->EvalResidual(0.0, false, nullptr, y.data(), yp.data(), f.data());
        const double R = friction == "lossless" ? 0.0 : TestLine().R;
        EXPECT_NEAR(y[0], 80e5, 1e-6);
        EXPECT_NEAR(y[0] - y[1], R * 2e-5, 1e-6 * R * 2e-5 + 1e-6);
        EXPECT_NEAR(f[0], 2e-5, 1e-12 * 2e-5);   // through(a): flow into the line at a
        EXPECT_NEAR(f[1], -2e-5, 1e-12 * 2e-5);  // through(b): flow into the line at b
        for (int r = 2; r < n; ++r) EXPECT_NEAR(f[r], 0.0, 1e-12) << "equation of " << c->vars()[r - 2].name;
      }
    }
  }
}

TEST(ModalLine, ParameterErrorsNameTheParameter) {
  const auto expect_error = [](core::GivenValues v, const std::string& part) {
    try {
      Make("hydraulic.ModalLine", v);
      ADD_FAILURE() << "no error, expected " << part;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  core::GivenValues v = TestLineValues("PQ", "dissipative", 8);
  v.texts["form"] = "PZ";
  expect_error(v, R"(components.line.params.form: expected one of "PQ", "QP", "PP", "QQ", got "PZ")");
  v = TestLineValues("PQ", "sticky", 8);
  expect_error(v, R"(components.line.params.friction: expected one of "lossless", "linear", "dissipative")");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals["d"] = 0.01;
  expect_error(v, "components.line.params.d: give d, or r, not both d and r");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals.erase("r");
  expect_error(v, "components.line.params.d: give d, or r");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals["E_wall"] = 2e11;
  expect_error(v, "components.line.params.beta: give beta, or E_wall and e_wall, not both");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals.erase("beta");
  v.reals["e_wall"] = 2e-3;
  expect_error(v, "components.line.params.E_wall: needed together with E_wall and e_wall");
  v = TestLineValues("PQ", "dissipative", 2.5);
  expect_error(v, "components.line.params.N: expected a whole number");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals["L"] = 0.0;
  expect_error(v, "components.line.params.L: must be positive");
  v = TestLineValues("PQ", "dissipative", 8);
  v.reals["static_correction"] = 0.5;
  expect_error(v, "components.line.params.static_correction: expected a whole number");
  v = TestLineValues("QQ", "dissipative", 8);
  v.reals["end_compliance"] = 1.0;
  expect_error(v, "components.line.params.end_compliance: the QQ form has the exact capacitance already");
}

TEST(ModalLine, FluidAndThinWallCompliance) {
  // Without rho/nu/beta the fluid gives them; a thin wall lowers the modulus: 1/beta = 1/beta_f + d/(E e).
  core::GivenValues v;
  v.reals = {{"L", 5.0}, {"d", 0.02}, {"E_wall", 2.1e11}, {"e_wall", 2e-3}};
  core::Fluid fluid;
  fluid.rho = 870.0;
  fluid.nu = 46e-6;
  fluid.beta_l = 1.6e9;
  fluid.R = 0.0;
  const core::Registry::Entry* e = DefaultRegistry().Find("hydraulic.ModalLine");
  const auto c = e->create(core::BuildParameters(*e->declaration, "line", "components.line", v, fluid));
  const auto& k = dynamic_cast<const hydraulic::ModalLine&>(*c).constants();
  EXPECT_DOUBLE_EQ(k.rho, 870.0);
  EXPECT_NEAR(k.nu, 46e-6, 1e-18);
  EXPECT_NEAR(1.0 / k.beta, 1.0 / 1.6e9 + 0.02 / (2.1e11 * 2e-3), 1e-22);
}

}  // namespace
}  // namespace hydromech
