// hydraulic.ServoValve against the closed forms of thesis section 3.3.1 and the derived
// values of section 4.1.3 (table 4.6).
//
// The closed forms (3.125)-(3.127) assume turbulent orifices Q = K a sqrt(dp). The
// component uses the laminar-turbulent law (3.99) on every path, which carries less flow
// at low Reynolds numbers. The closed forms are therefore checked exactly in the turbulent
// limit (delta = 100: k1 = 1/delta^2 makes the laminar term vanish) and the table-4.6 valve
// (delta = 0.10) is checked against them with the measured, documented deviation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "components/hydraulic/servo_valve.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using hydraulic::ServoValve;

constexpr double kRho = 876.0, kMu = 46e-6 * 876.0;
constexpr double kLpm = 1e-3 / 60.0;  // one l/min in m^3/s

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Table 4.6 with u0 = 0 (the offset only shifts the input) and the given delta; the
// leakage given as PA_x0 (default 0.82) or, with leak = "\"k\": 2", directly.
std::string Table46(double delta, double x0 = 0.0165, const std::string& leak = R"("PA_x0": 0.82)") {
  return R"({"w": "14.3 mm^2", "x0": )" + Num(x0) + ", " + leak + R"(, "Cd": 0.63, "delta": )" + Num(delta) +
         R"(, "w0": "160 rad/s", "zeta": 0.6})";
}

// Closed forms with blocked actuator ports (3.125)-(3.127), K = Cd sqrt(2/rho) w.
struct ClosedForm {
  double w, x0, k, Cd = 0.63;
  double f(double x) const {
    const double a = std::abs(x) / x0;
    return (1.0 + a) * (1.0 + a) * (1.0 + k * a) * (1.0 + k * a);  // (3.126)
  }
  double PA(double x, double PS, double PR) const {
    const double F = f(x);
    return x >= 0.0 ? (F * PS + PR) / (1.0 + F) : (PS + F * PR) / (1.0 + F);  // (3.125a)
  }
  double PB(double x, double PS, double PR) const { return PA(-x, PS, PR); }  // (3.125b)
  double QS(double x, double PS, double PR) const {
    const double K = Cd * std::sqrt(2.0 / kRho) * w;
    return 2.0 * K * std::sqrt(PS - PR) * (x0 + std::abs(x)) / std::sqrt(1.0 + f(x));  // (3.127)
  }
};

struct Blocked {
  double pa, pb, qs;
};

// Steady state with A and B blocked, P at PS, T at PR, spool at u (u0 = 0). A and B end in
// volumes, which take no flow at rest and carry the start guesses for KINSOL. From a zero
// guess the table-4.6 valve converges; the nearly turbulent delta = 100 (a sqrt law with a
// tiny laminar core) needs a guess near the solution, the closed form.
Blocked SteadyBlocked(const std::string& valve, double u, double PS, double PR = 0.0, double guess_a = 0.0,
                      double guess_b = 0.0) {
  const auto net = testing::Load(R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": )" + Num(PS) + R"(}},
      "tank": {"type": "hydraulic.Tank", "params": {"p": )" + Num(PR) + R"(}},
      "u": {"type": "signal.Constant", "params": {"k": )" + Num(u) + R"(}},
      "va": {"type": "hydraulic.Volume", "params": {"V": "0.1 L", "p0": )" + Num(guess_a) + R"(}},
      "vb": {"type": "hydraulic.Volume", "params": {"V": "0.1 L", "p0": )" + Num(guess_b) + R"(}},
      "valve": {"type": "hydraulic.ServoValve", "params": )" + valve + R"(}},
    "connections": [["src.a", "valve.P"], ["valve.T", "tank.a"], ["u.y", "valve.u"], ["valve.A", "va.a"],
                    ["valve.B", "vb.a"]],
    "simulation": {"init": "steady"},
    "outputs": ["valve.A.p", "valve.B.p", "valve.P.q", "valve.T.q", "valve.x", "valve.A.q"]})");
  std::vector<double> y, yp;
  solvers::InitialState(*net.network, testing::OptionsOf(net), y, yp);
  const auto value = [&](int k) { return net.network->Evaluate(net.probes[k], 0.0, y.data(), yp.data()); };
  // To KINSOL's tolerance (scaled residual 1e-11):
  EXPECT_NEAR(value(2), -value(3), 1e-8 * std::abs(value(2)));  // QS = QR (3.115)
  EXPECT_NEAR(value(5), 0.0, 1e-8 * std::abs(value(2)));        // blocked: QA = 0
  EXPECT_DOUBLE_EQ(value(4), u);                                  // x = u + u0 at rest
  return {value(0), value(1), value(2)};
}

const ServoValve& ValveOf(const netlists::LoadedNetlist& net) {
  return dynamic_cast<const ServoValve&>(net.network->component(net.network->FindInstance("valve")));
}

netlists::LoadedNetlist LoadValve(const std::string& valve) {
  return testing::Load(R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt"}},
    "components": {"u": {"type": "signal.Constant", "params": {"k": 0}},
                   "valve": {"type": "hydraulic.ServoValve", "params": )" +
                       valve + R"(}},
    "connections": [["u.y", "valve.u"]]})");
}

// (4.10)-(4.12): k from PA(x0)/PS; the closed form at x = x0 returns the ratio exactly.
TEST(ServoValve, LeakageCoefficientFromPressureRatio411) {
  const double k = hydraulic::ServoLeakageCoefficient(0.82);
  EXPECT_NEAR(k, 0.067187, 1e-6);  // by hand from (4.11): sqrt(0.82/0.18)/2 - 1
  const ClosedForm cf{14.3e-6, 0.0165, k};
  EXPECT_NEAR(cf.f(0.0165), 4.0 * (1.0 + k) * (1.0 + k), 1e-12);  // (4.10)
  EXPECT_NEAR(cf.PA(0.0165, 145e5, 0.0) / 145e5, 0.82, 1e-14);
  EXPECT_NEAR(ValveOf(LoadValve(Table46(0.1))).k(), k, 1e-15);
  EXPECT_NEAR(hydraulic::ServoLeakageCoefficient(0.8), 0.0, 1e-15);  // the feasibility edge (4.12)
}

TEST(ServoValve, InfeasiblePressureRatioIsRejected412) {
  for (const char* r : {"0.8", "0.75", "1.0"}) {
    try {
      LoadValve(R"({"w": 1e-5, "x0": 0.01, "PA_x0": )" + std::string(r) + R"(, "w0": 160, "zeta": 0.6})");
      ADD_FAILURE() << "PA_x0 = " << r << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("components.valve.params.PA_x0: must lie in (0.8, 1)"), std::string::npos)
          << e.what();
    }
  }
}

TEST(ServoValve, ParameterAlternativesAreExclusive) {
  const auto error = [](const std::string& params) {
    try {
      LoadValve(params);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string dyn = R"("w0": 160, "zeta": 0.6)";
  EXPECT_NE(error(R"({"x0": 0.01, "k": 0.1, )" + dyn + "}").find("params.w: give w, or Q_rated, I_rated and I_lin"),
            std::string::npos);
  EXPECT_NE(error(R"({"w": 1e-5, "Q_rated": 6e-4, "x0": 0.01, "k": 0.1, )" + dyn + "}").find("not both"),
            std::string::npos);
  EXPECT_NE(error(R"({"Q_rated": 6e-4, "I_rated": 0.3, "x0": 0.01, "k": 0.1, )" + dyn + "}").find("params.I_lin"),
            std::string::npos);
  EXPECT_NE(error(R"({"w": 1e-5, "k": 0.1, )" + dyn + "}").find("params.x0: give x0, or QS0 and dp_QS0"),
            std::string::npos);
  EXPECT_NE(error(R"({"w": 1e-5, "x0": 0.01, "k": 0.1, "PA_x0": 0.82, )" + dyn + "}").find("params.k"),
            std::string::npos);
  EXPECT_NE(error(R"({"w": 1e-5, "x0": 0, "k": 0.1, )" + dyn + "}").find("params.x0: must be positive"),
            std::string::npos);
}

// Erratum 1 of docs/validation.md: all four areas positive, continuous at x = 0, the return
// area falls with x > 0 (leakage) and opens as w (x0 - x) for x < 0.
TEST(ServoValve, SpoolAreas3119WithErratum1) {
  const double w = 14.3e-6, x0 = 0.0165, k = 0.067;
  const auto at = [&](double x) { return hydraulic::ServoSpoolAreas(x, w, x0, k); };
  EXPECT_DOUBLE_EQ(at(0.0).sa, w * x0);
  EXPECT_DOUBLE_EQ(at(0.0).at, w * x0);
  EXPECT_NEAR(at(-1e-15).sa, w * x0, 1e-18);
  EXPECT_NEAR(at(-1e-15).at, w * x0, 1e-18);
  // The C1 blend over |x| < eps: exact at 0 and outside, slope w (1+k)/2 at 0, C1 at +-eps.
  const double eps = 1e-4;
  core::Jet x(0.0);
  x.d[0] = 1.0;
  const auto blended = hydraulic::ServoSpoolAreas(x, w, x0, k, eps);
  EXPECT_DOUBLE_EQ(blended.sa.v, w * x0);
  EXPECT_NEAR(blended.sa.d[0], w * (1.0 + k) / 2.0, 1e-12 * w);
  EXPECT_NEAR(blended.at.d[0], -w * (1.0 + k) / 2.0, 1e-12 * w);
  for (double edge : {-eps, eps}) {
    for (double side : {-1e-9, 1e-9}) {
      core::Jet xe(edge + side);
      xe.d[0] = 1.0;
      const auto a = hydraulic::ServoSpoolAreas(xe, w, x0, k, eps), exact = hydraulic::ServoSpoolAreas(xe, w, x0, k);
      EXPECT_NEAR(a.sa.v, exact.sa.v, 1e-12 * w * x0);
      EXPECT_NEAR(a.sa.d[0], exact.sa.d[0], 1e-4 * w);
    }
  }
  for (double xi = -eps; xi <= eps; xi += eps / 50) {
    const double dev = hydraulic::ServoSupplyArea(xi, w, x0, k, eps) - hydraulic::ServoSupplyArea(xi, w, x0, k, 0.0);
    EXPECT_LE(std::abs(dev), 0.09 * w * (1.0 - k) * eps);
  }
  for (double x = -1.0; x <= 1.0; x += 0.01) {
    EXPECT_GT(at(x).sa, 0.0);
    EXPECT_GT(at(x).at, 0.0);
  }
  EXPECT_DOUBLE_EQ(at(0.5).sa, w * (x0 + 0.5));
  EXPECT_DOUBLE_EQ(at(0.5).at, w * x0 * x0 / (x0 + k * 0.5));
  EXPECT_DOUBLE_EQ(at(-0.5).at, w * (x0 + 0.5));
  EXPECT_DOUBLE_EQ(at(-0.5).sa, w * x0 * x0 / (x0 + k * 0.5));
}

// Port flows (3.114) from the four orifice flows, and conservation.
TEST(ServoValve, PortFlows3114) {
  const auto net = LoadValve(Table46(0.1));
  const ServoValve& v = ValveOf(net);
  // Locals: P, T, A, B, u, x, x_spool, v_spool.
  for (double xs : {-0.05, -0.003, 0.0, 0.01, 0.2}) {
    const double y[8] = {145e5, 1e5, 60e5, 20e5, 0.0, xs, xs, 0.0}, yp[8] = {};
    double f[8];
    v.EvalResidual(0.0, false, nullptr, y, yp, f);
    const auto a = hydraulic::ServoSpoolAreas(xs, v.w(), v.x0(), v.k());
    const auto q = [&](double dp, double area) { return hydraulic::OrificeFlow(dp, area, kRho, kMu, 0.63, 0.1); };
    const double q_sa = q(145e5 - 60e5, a.sa), q_at = q(60e5 - 1e5, a.at);
    const double q_pb = q(145e5 - 20e5, a.at), q_bt = q(20e5 - 1e5, a.sa);
    EXPECT_DOUBLE_EQ(f[0], q_sa + q_pb);        // into P: QS (3.114a)
    EXPECT_DOUBLE_EQ(f[1], -(q_at + q_bt));     // out of T: QR (3.114b)
    EXPECT_DOUBLE_EQ(f[2], -(q_sa - q_at));     // out of A: QA (3.114c)
    EXPECT_DOUBLE_EQ(f[3], -(q_pb - q_bt));     // out of B
    EXPECT_NEAR(f[0] + f[1] + f[2] + f[3], 0.0, 1e-15);
  }
}

// (3.125) at x = 0: PA = PB = (PS + PR)/2, exactly also with the laminar part (the two
// orifices of each leg are equal at x = 0).
TEST(ServoValve, CentredSpoolHalvesTheSupplyPressure) {
  for (double delta : {0.1, 100.0}) {
    const Blocked b = SteadyBlocked(Table46(delta), 0.0, 145e5, 2e5);
    EXPECT_NEAR(b.pa, 73.5e5, 1e-9 * 145e5) << "delta = " << delta;
    EXPECT_NEAR(b.pb, 73.5e5, 1e-9 * 145e5) << "delta = " << delta;
    std::printf("PA(0) = %.6f bar, PB(0) = %.6f bar (PS = 145 bar, PR = 2 bar, delta = %g)\n", b.pa / 1e5,
                b.pb / 1e5, delta);
  }
}

// PA(x0)/PS: 0.82 by construction of k in the closed form; the turbulent limit of the
// component reproduces it, the table-4.6 valve (delta = 0.10) gives 0.8178 (as the
// hand-written reference). Both orifices of a leg carry the same flow, so the larger supply
// opening (2 w x0 against w x0/(1+k)) runs at the lower Reynolds number (Re ~ Q/Dh), loses
// relatively more to the laminar term and takes a larger share of the pressure drop.
TEST(ServoValve, BlockedPortPressureAtMinimumOpening) {
  const double PS = 145e5, x0 = 0.0165;
  const ClosedForm closed{14.3e-6, x0, hydraulic::ServoLeakageCoefficient(0.82)};
  const double turbulent =
      SteadyBlocked(Table46(100.0), x0, PS, 0.0, closed.PA(x0, PS, 0.0), closed.PB(x0, PS, 0.0)).pa / PS;
  const double table = SteadyBlocked(Table46(0.1), x0, PS).pa / PS;
  std::printf("PA(x0)/PS: turbulent limit %.6f, delta = 0.10: %.6f (closed form 0.82)\n", turbulent, table);
  EXPECT_NEAR(turbulent, 0.82, 1e-6);
  EXPECT_NEAR(table, 0.8178, 2e-4);
  EXPECT_LT(table, 0.82);
}

// Figs. 3.22a and 3.24: pressure sensitivity PA, PB and leakage QS over -4 % .. +4 %, for
// the table-4.6 valve (x0 = 0.0165, k = 0.067 from PA_x0 = 0.82) and for a valve with the
// shapes drawn in chapter 3 (x0 = 0.006 of section 4.1.3, k = 2: full pressure within about
// 1 %, leakage largest at the centre). By (3.127), dQS/d|x| at x = 0 is proportional to
// 1 - (1+k)/2: the leakage falls off the centre only for k > 1, and rises for the table valve.
struct SweepCase {
  const char* name;
  double x0;
  std::string leak;
  ClosedForm closed;
  double flow_tolerance;  // of the laminar-turbulent (delta = 0.10) leakage against (3.127)
};

SweepCase Table46Case() {
  return {"table 4.6", 0.0165, R"("PA_x0": 0.82)", {14.3e-6, 0.0165, hydraulic::ServoLeakageCoefficient(0.82)}, 0.03};
}
// Its small openings at |x| = 4 % run at low Reynolds numbers: 8.7 % below (3.127).
SweepCase Chapter3Case() { return {"x0 = 0.006, k = 2", 0.006, R"("k": 2)", {14.3e-6, 0.006, 2.0}, 0.1}; }

constexpr double kSweepPS = 145e5, kSweepPR = 0.0;

struct Worst {
  double pressure = 0.0, flow = 0.0;  // max |PA - closed|/PS, max |QS/closed - 1|
};

Worst Sweep(const SweepCase& c, double delta) {
  const bool guess = delta > 1.0;  // nearly turbulent: start KINSOL at the closed form
  Worst w;
  for (int i = -16; i <= 16; ++i) {
    const double x = 0.0025 * i, PS = kSweepPS, PR = kSweepPR;
    const std::string valve = Table46(delta, c.x0, c.leak);
    const Blocked b = guess ? SteadyBlocked(valve, x, PS, PR, c.closed.PA(x, PS, PR), c.closed.PB(x, PS, PR))
                            : SteadyBlocked(valve, x, PS, PR);
    w.pressure = std::max({w.pressure, std::abs(b.pa - c.closed.PA(x, PS, PR)) / PS,
                           std::abs(b.pb - c.closed.PB(x, PS, PR)) / PS});
    w.flow = std::max(w.flow, std::abs(b.qs / c.closed.QS(x, PS, PR) - 1.0));
    // The legs mirror each other, so PA + PB = PS + PR for any orifice law (3.125).
    EXPECT_NEAR(b.pa + b.pb, PS + PR, 1e-9 * PS) << c.name << ", x = " << x;
  }
  return w;
}

TEST(ServoValveSweep, PressureSensitivityFigure322a) {
  for (const SweepCase& c : {Table46Case(), Chapter3Case()}) {
    const Worst turbulent = Sweep(c, 100.0), table = Sweep(c, 0.1);
    std::printf("pressure sensitivity -4..4 %% (%s): max |PA - (3.125)|/PS = %.2e (turbulent limit), %.2e (delta = 0.10)\n",
                c.name, turbulent.pressure, table.pressure);
    EXPECT_LT(turbulent.pressure, 1e-6) << c.name;
    EXPECT_LT(table.pressure, 5e-3) << c.name;
  }
  // Shapes: monotone from PR to PS through PS/2 at 0; the chapter-3 valve is above 95 % at 1 %.
  const ClosedForm table = Table46Case().closed, sharp = Chapter3Case().closed;
  for (double x = -0.04; x < 0.04; x += 0.001) {
    EXPECT_LT(table.PA(x, kSweepPS, 0.0), table.PA(x + 0.001, kSweepPS, 0.0));
    EXPECT_GT(table.PB(x, kSweepPS, 0.0), table.PB(x + 0.001, kSweepPS, 0.0));
  }
  EXPECT_GT(table.PA(0.04, kSweepPS, 0.0) / kSweepPS, 0.9);
  EXPECT_GT(sharp.PA(0.01, kSweepPS, 0.0) / kSweepPS, 0.95);
  EXPECT_LT(sharp.PA(-0.01, kSweepPS, 0.0) / kSweepPS, 0.05);
}

TEST(ServoValveSweep, LeakageFlowFigure324) {
  for (const SweepCase& c : {Table46Case(), Chapter3Case()}) {
    const Worst turbulent = Sweep(c, 100.0), table = Sweep(c, 0.1);
    std::printf("leakage -4..4 %% (%s): max |QS/(3.127) - 1| = %.2e (turbulent limit), %.2e (delta = 0.10)\n", c.name,
                turbulent.flow, table.flow);
    EXPECT_LT(turbulent.flow, 1e-6) << c.name;
    EXPECT_LT(table.flow, c.flow_tolerance) << c.name;
  }
  // Fig. 3.24 (k > 1): largest at x = 0, falling symmetrically on both sides.
  const ClosedForm sharp = Chapter3Case().closed, table = Table46Case().closed;
  for (double x = 0.0; x < 0.04; x += 0.001) {
    EXPECT_GT(sharp.QS(x, kSweepPS, 0.0), sharp.QS(x + 0.001, kSweepPS, 0.0));
    EXPECT_NEAR(sharp.QS(x, kSweepPS, 0.0), sharp.QS(-x, kSweepPS, 0.0), 1e-18);
  }
  // k = 0.067 < 1: the leakage first rises off the centre.
  EXPECT_GT(table.QS(0.01, kSweepPS, 0.0), table.QS(0.0, kSweepPS, 0.0));
}

// Section 4.1.3 with the datasheet values of table 4.5 (40 l/min at 70 bar, 300 mA,
// linearised 249 mA) and the null leakage QS0 = 1.00 l/min at 210 bar.
TEST(ServoValve, RatingParameterisationSection413) {
  const std::string rating = R"("Q_rated": "40 l/min", "I_rated": "300 mA", "I_lin": "249 mA", "Cd": 0.63)";
  const std::string dyn = R"("k": 0.1, "w0": 160, "zeta": 0.6)";
  // The netlist owns the valve: keep it alive while the reference is used.
  const netlists::LoadedNetlist net = LoadValve("{" + rating + R"(, "QS0": "1.00 l/min", "dp_QS0": "210 bar", )" + dyn + "}");
  const ServoValve& v = ValveOf(net);
  std::printf("rating: w = %.4f mm^2 (4.7: 14.3), x0 = %.5f (4.8: 0.006), A0 = %.4f mm^2 (4.14/4.16: 0.086)\n",
              v.w() * 1e6, v.x0(), v.A0() * 1e6);
  EXPECT_NEAR(v.w(), 14.26e-6, 0.01e-6);  // (4.4), (4.7)
  EXPECT_NEAR(v.x0(), 0.006, 2e-5);       // (4.8), inverse of (4.13)
  EXPECT_NEAR(v.A0(), 0.086e-6, 0.001e-6);  // (4.16) A0 = w x0
  // (4.14): A0 from QS0 directly, each of two orifices in series at PS/2 carries QS0/2.
  const double a0_414 = std::sqrt(2.0) * 0.5 * kLpm / (0.63 * std::sqrt(2.0 / kRho) * std::sqrt(210e5));
  EXPECT_NEAR(v.A0(), a0_414, 1e-12 * a0_414);
  // (4.17): the whole 5 % quiescent flow through the main stage gives x0 = 3.59 mA / 300 mA = 0.012.
  const netlists::LoadedNetlist net_max =
      LoadValve("{" + rating + R"(, "QS0": "2 l/min", "dp_QS0": "210 bar", )" + dyn + "}");
  const ServoValve& vmax = ValveOf(net_max);
  EXPECT_NEAR(vmax.x0() * 0.3, 3.59e-3, 0.005e-3);
  EXPECT_NEAR(vmax.x0(), 0.012, 1e-4);
}

// (4.13), (4.18): QS0 at x0 = 0.006 from the closed form (3.127), and as simulated.
TEST(ServoValve, NullLeakage413And418) {
  const double w = ValveOf(LoadValve(R"({"Q_rated": "40 l/min", "I_rated": "300 mA", "I_lin": "249 mA", "x0": 0.006,
                                         "PA_x0": 0.82, "w0": 160, "zeta": 0.6})"))
                       .w();
  const ClosedForm closed{w, 0.006, hydraulic::ServoLeakageCoefficient(0.82)};
  EXPECT_NEAR(closed.QS(0.0, 210e5, 0.0) / kLpm, 1.00, 0.005);  // (4.13)
  EXPECT_NEAR(closed.QS(0.0, 145e5, 0.0) / kLpm, 0.83, 0.005);  // (4.18)
  const std::string valve = R"({"w": )" + Num(w) + R"(, "x0": 0.006, "PA_x0": 0.82, "w0": 160, "zeta": 0.6, "delta": )";
  for (double PS : {210e5, 145e5}) {
    const double turbulent = SteadyBlocked(valve + "100}", 0.0, PS, 0.0, PS / 2, PS / 2).qs;
    const double table = SteadyBlocked(valve + "0.1}", 0.0, PS).qs;
    std::printf("QS0 at %g bar: closed form %.4f l/min, turbulent limit %.4f, delta = 0.10: %.4f\n", PS / 1e5,
                closed.QS(0.0, PS, 0.0) / kLpm, turbulent / kLpm, table / kLpm);
    EXPECT_NEAR(turbulent, closed.QS(0.0, PS, 0.0), 1e-6 * turbulent);
    EXPECT_LT(table, turbulent);
    EXPECT_GT(table, 0.95 * turbulent);
  }
}

// (3.129): the spool's response to a step of u, simulated with IDA, against the
// second-order closed form at every output time.
TEST(ServoValve, SpoolStepResponse3129) {
  const double w0 = 160.0, zeta = 0.6, u0 = -0.02, height = 0.05, t_step = 0.01;
  const auto net = testing::Load(R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "145 bar"}},
      "tank": {"type": "hydraulic.Tank"},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "4.44 L"}},
      "u": {"type": "signal.Step", "params": {"offset": 0, "height": )" + Num(height) + R"(, "t_step": )" +
                                 Num(t_step) + R"(}},
      "valve": {"type": "hydraulic.ServoValve", "params": {"w": "14.3 mm^2", "x0": 0.0165, "PA_x0": 0.82,
                "Cd": 0.63, "delta": 0.1, "w0": )" + Num(w0) + R"(, "zeta": )" + Num(zeta) + R"(, "u0": )" + Num(u0) + R"(}}},
    "connections": [["src.a", "valve.P"], ["valve.T", "tank.a"], ["valve.A", "vol.a"], ["u.y", "valve.u"]],
    "simulation": {"t_end": 0.1, "rtol": 1e-9, "atol": 1e-9, "output_interval": "0.5 ms"},
    "outputs": ["valve.x", "valve.v_spool", "vol.a.p"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  ASSERT_EQ(tr.t.size(), 201u);
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  double worst = 0.0, worst_v = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double tau = tr.t[i] - t_step;
    double x = u0, v = 0.0;
    if (tau > 0.0) {
      const double e = std::exp(-zeta * w0 * tau);
      x = u0 + height * (1.0 - e * (std::cos(wd * tau) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * tau)));
      v = height * w0 / std::sqrt(1.0 - zeta * zeta) * e * std::sin(wd * tau);
    }
    worst = std::max(worst, std::abs(tr[0][i] - x));
    worst_v = std::max(worst_v, std::abs(tr[1][i] - v));
  }
  std::printf("spool step: max |x - closed form| = %.2e, max |v - closed form| = %.2e 1/s\n", worst, worst_v);
  EXPECT_LT(worst, 1e-6 * height);
  EXPECT_LT(worst_v, 1e-5 * height * w0);
  // Overshoot exp(-zeta pi / sqrt(1 - zeta^2)) = 9.5 %, and the pressure rises towards PS.
  EXPECT_GT(tr[2].back(), tr[2].front());
}

}  // namespace
}  // namespace hydromech
