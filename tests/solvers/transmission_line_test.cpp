// Transmission lines in networks, verified against the exact line (docs/transmission-lines.md,
// "Verification"; derivation step 1.10): modal poles from the assembled matrix,
// frequency responses and peaks through freqresp, the closed-end step through
// run (IDA), DC, passivity, energy and mass, the structural rules, the
// quarter-wave resonances, convergence in N, and the lumped chains.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "components/hydraulic/line_math.hpp"
#include "components/hydraulic/modal_line.hpp"
#include "linear_test_support.hpp"

namespace hydromech {
namespace {

using hydraulic::line::ExactLine;
using hydraulic::line::Friction;
using hydraulic::line::LineConstants;
using solvers::Complex;
using testing::LinearizeNetlist;
using testing::RunCli;
using testing::Siso;
using testing::TempDir;

constexpr double kPi = std::numbers::pi;
const LineConstants kLine = LineConstants::Make(10.0, 5e-3, 870.0, 4.6e-5, 1.5e9);  // 1.10.1

std::string LineParams(const std::string& type, const std::string& form, const std::string& friction, int N,
                       const std::string& extra = "") {
  return R"({"type": ")" + type + R"(", "params": {"L": 10, "r": "5 mm", "rho": 870, "nu": 4.6e-5, "beta": 1.5e9, "N": )" +
         std::to_string(N) + R"(, "form": ")" + form + "\"" + (friction.empty() ? "" : R"(, "friction": ")" + friction + "\"") +
         extra + "}}";
}

/// P1 imposed at a by a pressure source driven by the signal u; b blocked (Q2 = 0).
std::string ClosedEnd(const std::string& line, const std::string& simulation = "") {
  return R"({
  "name": "closed_end",
  "components": {
    "u": {"type": "signal.Constant", "params": {"k": 0}},
    "src": {"type": "hydraulic.PressureSource"},
    "line": )" + line + R"(
  },
  "connections": [["u.y", "src.p_in"], ["src.a", "line.a"]])" +
         (simulation.empty() ? "" : ",\n  " + simulation) + "\n}";
}

std::string Modal(const std::string& form, const std::string& friction, int N, const std::string& extra = "") {
  return LineParams("hydraulic.ModalLine", form, friction, N, extra);
}

/// The complex poles (Im > 0) sorted by frequency.
std::vector<solvers::Pole> ComplexPoles(const solvers::DescriptorSystem& sys) {
  std::vector<solvers::Pole> out;
  for (const auto& p : solvers::Poles(sys)) {
    if (p.p.imag() > 0.0) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.f_n < b.f_n; });
  return out;
}

TEST(TransmissionLine, DissipativePolesOfTheAssembledModalMatrixTable1102) {
  // Quarter-wave family (mixed form, closed end).
  const auto mixed = ComplexPoles(LinearizeNetlist(ClosedEnd(Modal("PQ", "dissipative", 8)), {"u.y"}, {}).sys);
  ASSERT_GE(mixed.size(), 4u);
  const double f[] = {30.735, 94.771, 159.316, 224.069};
  const double zeta[] = {0.07641, 0.04167, 0.03172, 0.02656};
  const Complex p[] = {{-14.7566, 192.5505}, {-24.8148, 594.9460}, {-31.7497, 1000.5052}, {-37.3889, 1407.3684}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(mixed[k].f_n, f[k], 5e-4) << "mode " << k + 1;
    EXPECT_NEAR(mixed[k].zeta, zeta[k], 5e-6) << "mode " << k + 1;
    EXPECT_NEAR(mixed[k].p.real(), p[k].real(), 5e-5) << "mode " << k + 1;
    EXPECT_NEAR(mixed[k].p.imag(), p[k].imag(), 5e-5) << "mode " << k + 1;
  }
  // Linear friction: the exact quadratic modes of 1.5.2 (lossless frequency, zeta = 8 Dn / ((2k-1) pi)).
  const auto lf = ComplexPoles(LinearizeNetlist(ClosedEnd(Modal("PQ", "linear", 8)), {"u.y"}, {}).sys);
  const double f_lossless[] = {32.827, 98.480, 164.133, 229.786};
  const double zeta_lf[] = {0.03568, 0.01189, 0.00714, 0.00510};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(lf[k].zeta, zeta_lf[k], 5e-6) << "mode " << k + 1;
    EXPECT_NEAR(lf[k].f_n, f_lossless[k], 5e-4) << "mode " << k + 1;  // undamped natural frequency
  }

  // Half-wave family (Y form with both ends at imposed pressures; Z form with both ends blocked).
  const double fh[] = {62.645, 127.008, 191.673, 256.494};
  const double zh[] = {0.05194, 0.03571, 0.02880, 0.02476};
  const std::string pp = R"({
    "components": {
      "u": {"type": "signal.Constant", "params": {"k": 0}},
      "src": {"type": "hydraulic.PressureSource"},
      "tank": {"type": "hydraulic.Tank"},
      "line": )" + Modal("PP", "dissipative", 8) + R"(
    },
    "connections": [["u.y", "src.p_in"], ["src.a", "line.a"], ["line.b", "tank.a"]]
  })";
  const std::string qq = ClosedEnd(Modal("QQ", "dissipative", 8));  // a fed through R_c by the source: see below
  const std::string qq_blocked = R"({
    "components": {"line": )" + Modal("QQ", "dissipative", 8) + R"(},
    "connections": []
  })";
  for (const std::string& netlist : {pp, qq_blocked}) {
    const auto half = ComplexPoles(LinearizeNetlist(netlist, {}, {}).sys);
    ASSERT_GE(half.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(half[k].f_n, fh[k], 5e-4) << "mode " << k + 1;
      EXPECT_NEAR(half[k].zeta, zh[k], 5e-6) << "mode " << k + 1;
    }
  }
  (void)qq;
}

TEST(TransmissionLine, QuarterWaveResonancesOfALosslessLineN16) {
  const auto l = LinearizeNetlist(ClosedEnd(Modal("PQ", "lossless", 16)), {"u.y"}, {"line.b.p"});
  const auto poles = ComplexPoles(l.sys);
  ASSERT_GE(poles.size(), 3u);
  for (int k = 1; k <= 3; ++k) {
    const double fk = (2 * k - 1) * kLine.c / (4 * kLine.L);
    EXPECT_NEAR(poles[k - 1].f_n / fk, 1.0, 1e-3) << "mode " << k;
    EXPECT_NEAR(poles[k - 1].zeta, 0.0, 1e-9) << "mode " << k;
    // The resonance in the response: on a 0.01 % grid over +-1 %, the largest |P2/P1| sits within 0.1 % of f_k.
    std::vector<double> f;
    for (int i = -100; i <= 100; ++i) f.push_back(fk * (1.0 + 1e-4 * i + 0.5e-4));  // never exactly on the pole
    const auto g = Siso(l.sys, f);
    size_t best = 0;
    for (size_t i = 0; i < g.size(); ++i) best = std::abs(g[i]) > std::abs(g[best]) ? i : best;
    EXPECT_NEAR(f[best] / fk, 1.0, 1e-3) << "mode " << k;
    EXPECT_GT(std::abs(g[best]), 100.0) << "mode " << k;
  }
}

/// Local maxima of |g| on the grid f, refined by a parabola through the three points (in f, |g|).
std::vector<std::pair<double, double>> Peaks(const std::vector<double>& f, const std::vector<Complex>& g) {
  std::vector<std::pair<double, double>> out;
  for (size_t i = 1; i + 1 < g.size(); ++i) {
    const double a = std::abs(g[i - 1]), b = std::abs(g[i]), c = std::abs(g[i + 1]);
    if (b > a && b >= c) {
      const double h = f[i + 1] - f[i];  // linear grid
      const double d = 0.5 * (a - c) / (a - 2 * b + c);
      out.emplace_back(f[i] + d * h, b - 0.25 * (a - c) * d);
    }
  }
  return out;
}

std::vector<double> LinearGrid(double f0, double f1, int n) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.push_back(f0 + (f1 - f0) * i / (n - 1));
  return f;
}

struct PathCheck {
  double max_error;  // max |G - exact| / peak over the band
  std::vector<std::pair<double, double>> peaks, exact_peaks;
};

PathCheck ComparePath(const std::vector<Complex>& g, const std::vector<Complex>& exact, const std::vector<double>& f) {
  PathCheck c;
  double peak = 0.0, err = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    peak = std::max(peak, std::abs(exact[i]));
    err = std::max(err, std::abs(g[i] - exact[i]));
  }
  c.max_error = err / peak;
  c.peaks = Peaks(f, g);
  c.exact_peaks = Peaks(f, exact);
  return c;
}

// 1.10.3-1.10.4: modal PQ, N = 8, R-L friction, static correction, over 0 .. 0.75 f_N.
TEST(TransmissionLine, FrequencyResponsesAgainstTheExactLine1103And1104) {
  const ExactLine exact{kLine, Friction::kDissipative};
  const double f_N = 15 * kLine.c / (4 * kLine.L);  // (2N - 1) c / (4 L)
  const std::vector<double> f = LinearGrid(0.5, 0.75 * f_N, 7400);  // 0.05 Hz steps

  // P1 -> P2 = 1/cosh(Gamma), through the CLI: the tabulated values and the peak.
  {
    TempDir dir;
    const std::string netlist = dir.Write("closed.json", ClosedEnd(Modal("PQ", "dissipative", 8)));
    auto r = RunCli("freqresp closed.json --input u.y --output line.b.p --frequencies 5,20,30,60,100 -o table.csv",
                    dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto rows = testing::ReadCsv(dir.path() + "/table.csv");
    ASSERT_EQ(rows.size(), 5u);
    for (const auto& row : rows) {
      const Complex want = exact.InvCosh(Complex(0.0, 2 * kPi * row[0]));
      EXPECT_LE(std::abs(Complex(row[4], row[5]) - want), 0.04 * 8.5795) << row[0] << " Hz";
    }
    r = RunCli("freqresp closed.json --input u.y --output line.b.p --f-min 28 --f-max 33 --points 2001 -o peak.csv",
               dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto fine = testing::ReadCsv(dir.path() + "/peak.csv");
    size_t best = 0;
    for (size_t i = 0; i < fine.size(); ++i) best = fine[i][1] > fine[best][1] ? i : best;
    EXPECT_NEAR(fine[best][1] / 8.5795, 1.0, 0.02) << "peak height";
    EXPECT_NEAR(fine[best][0] / 30.646, 1.0, 5e-4) << "peak frequency";
  }

  // All three paths over the band, through the library.
  const auto closed = LinearizeNetlist(ClosedEnd(Modal("PQ", "dissipative", 8)), {"u.y"}, {"line.b.p", "line.a.q"});
  const auto G = solvers::FrequencyResponse(closed.sys, f);
  // Zc tanh(Gamma) = -P2/Q2 with P1 = 0: a flow source q into the line at b (Q2 = -q).
  const auto driven = LinearizeNetlist(R"({
    "components": {
      "v": {"type": "signal.Constant", "params": {"k": 0}},
      "fs": {"type": "hydraulic.FlowSource"},
      "tank": {"type": "hydraulic.Tank"},
      "line": )" + Modal("PQ", "dissipative", 8) + R"(
    },
    "connections": [["v.y", "fs.q_in"], ["fs.a", "line.b"], ["tank.a", "line.a"]]
  })",
                                       {"v.y"}, {"line.b.p"});
  const auto zt = Siso(driven.sys, f);
  std::vector<Complex> p2, q1, ex_p2, ex_q1, ex_zt, g_zt;
  for (size_t i = 0; i < f.size(); ++i) {
    const Complex s(0.0, 2 * kPi * f[i]);
    p2.push_back(G[i][0][0]);
    q1.push_back(G[i][1][0]);
    ex_p2.push_back(exact.InvCosh(s));
    ex_q1.push_back(exact.TanhOverZc(s));
    ex_zt.push_back(exact.ZcTanh(s));
    g_zt.push_back(zt[i]);
  }
  struct Path {
    const char* name;
    PathCheck check;
    double error_tol, frequency_tol;
  };
  const Path paths[] = {{"1/cosh", ComparePath(p2, ex_p2, f), 0.04, 5e-4},
                        {"tanh/Zc", ComparePath(q1, ex_q1, f), 0.08, 3e-3},
                        {"Zc tanh", ComparePath(g_zt, ex_zt, f), 0.08, 3e-3}};
  for (const Path& p : paths) {
    SCOPED_TRACE(p.name);
    std::printf("%s: max error %.4f of the peak; peaks (modal / exact):", p.name, p.check.max_error);
    EXPECT_LE(p.check.max_error, p.error_tol);
    ASSERT_GE(p.check.exact_peaks.size(), 5u);
    ASSERT_GE(p.check.peaks.size(), 5u);
    for (int k = 0; k < 5; ++k) {
      const auto& m = p.check.peaks[k];
      const auto& e = p.check.exact_peaks[k];
      std::printf(" %.3f Hz %.4g / %.3f Hz %.4g;", m.first, m.second, e.first, e.second);
      EXPECT_NEAR(m.second / e.second, 1.0, 0.02) << "peak height of mode " << k + 1;
      EXPECT_NEAR(m.first / e.first, 1.0, p.frequency_tol) << "peak frequency of mode " << k + 1;
    }
    std::printf("\n");
  }
  EXPECT_NEAR(paths[0].check.exact_peaks[0].second, 8.5795, 1e-3);  // the exact line's peak
  EXPECT_NEAR(paths[0].check.exact_peaks[0].first, 30.646, 1e-2);
}

// The truncation error: for linear friction the modes are exact term by term (1.5.2), so the
// error against the exact 1/cosh(Gamma) is the truncation alone. (With dissipative friction a
// residue mismatch of about 3 % of the first peak remains for every N, 1.7.3; its truncation
// error falls with N in the step response, ClosedEndUnitStepThroughRun1105.)
TEST(TransmissionLine, ConvergenceInNAgainstTheExactInverseCosh) {
  const ExactLine exact{kLine, Friction::kLinear};
  const std::vector<double> f = LinearGrid(0.5, 150.0, 3000);  // below 0.75 f_N for N = 4
  double previous = INFINITY;
  for (int N : {4, 8, 16}) {
    const auto l = LinearizeNetlist(ClosedEnd(Modal("PQ", "linear", N)), {"u.y"}, {"line.b.p"});
    const auto g = Siso(l.sys, f);
    double err = 0.0;
    for (size_t i = 0; i < f.size(); ++i) err = std::max(err, std::abs(g[i] - exact.InvCosh(Complex(0, 2 * kPi * f[i]))));
    std::printf("N = %d: max |P2/P1 - 1/cosh Gamma| (linear friction) = %.4f (1 - 150 Hz)\n", N, err);
    EXPECT_LT(err, 0.6 * previous) << "N = " << N;
    previous = err;
  }
  EXPECT_LT(previous, 0.05);
}

// 1.10.5: P1 = 1 for t >= 0, b blocked, through `hydromech run` (IDA), sampled at t/T.
TEST(TransmissionLine, ClosedEndUnitStepThroughRun1105) {
  const double T = kLine.T;
  const double tt[] = {0.5, 1.5, 2.0, 2.5, 4.0, 6.0, 8.0, 10, 20, 40};
  const double exact[] = {0.00000, 1.78429, 1.83755, 1.86086, 0.36012, 1.47448, 0.67293, 1.20661, 1.06535, 1.00711};
  const double modal8[] = {0.0495, 1.7839, 1.8322, 1.8423, 0.3429, 1.4902, 0.6576, 1.2187, 1.0622, 1.0076};
  const double modal16[] = {0.0248, 1.7999, 1.8413, 1.8522, 0.3424, 1.4882, 0.6589, 1.2184, 1.0622, 1.0076};
  TempDir dir;
  double previous = INFINITY;
  for (int N : {4, 8, 16}) {
    char sim[256];
    std::snprintf(sim, sizeof sim,
                  R"("simulation": {"t0": %.10g, "t_end": %.10g, "rtol": 1e-8, "atol": 1e-8, "output_interval": %.10g},
  "outputs": [{"name": "P2", "var": "line.b.p", "scale": 1e-5}])",
                  -0.5 * T, 40.0 * T, 0.5 * T);
    std::string json = ClosedEnd(Modal("PQ", "dissipative", N), sim);
    // A 1 bar step at t = 0 in place of the constant.
    json.replace(json.find(R"({"type": "signal.Constant", "params": {"k": 0}})"),
                 std::string(R"({"type": "signal.Constant", "params": {"k": 0}})").size(),
                 R"({"type": "signal.Step", "params": {"offset": 0, "height": "1 bar", "t_step": 0}})");
    dir.Write("step.json", json);
    const auto r = RunCli("run step.json -o step.csv --quiet", dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto rows = testing::ReadCsv(dir.path() + "/step.csv");
    double worst_exact = 0.0;
    for (int i = 0; i < 10; ++i) {
      const auto& row = rows[static_cast<size_t>(std::lround(tt[i] * 2.0)) + 1];  // t = -T/2 + k T/2
      ASSERT_NEAR(row[0] / T, tt[i], 1e-6);
      if (N > 4) {
        EXPECT_NEAR(row[1], N == 8 ? modal8[i] : modal16[i], 2e-4) << "N = " << N << ", t/T = " << tt[i];
      }
      worst_exact = std::max(worst_exact, std::abs(row[1] - exact[i]));
    }
    std::printf("N = %d: max |P2 - exact| at the sample times = %.4f\n", N, worst_exact);
    EXPECT_LE(worst_exact, N == 4 ? 0.1 : (N == 8 ? 0.052 : 0.027)) << "N = " << N;  // exact-line reference: 0.099, 0.050, 0.025
    EXPECT_LT(worst_exact, 0.6 * previous) << "N = " << N;  // convergence in N
    previous = worst_exact;
    // No response before T apart from the modal precursor; final value 1.
    EXPECT_NEAR(rows.back()[1], 1.0, 0.01);
  }
}

/// p_a - p_b and the flows at steady flow Q0 from a to b with a pressure level of 100 bar.
struct SteadyFlow {
  double dp, qa, qb;
};
SteadyFlow Steady(const std::string& form, const std::string& extra) {
  const double Q0 = 2e-5, P = 100e5;
  const bool a_pressure = form == "PQ" || form == "PP";
  const bool b_pressure = form == "QP" || form == "PP" || form == "QQ";
  char buf[128];
  std::string comps, conns;
  std::snprintf(buf, sizeof buf, R"("pa": {"type": "hydraulic.PressureSource", "params": {"p": %.17g}},)", P);
  if (a_pressure) comps += buf;
  std::snprintf(buf, sizeof buf, R"("qa": {"type": "hydraulic.FlowSource", "params": {"q": %.17g}},)", Q0);
  if (!a_pressure) comps += buf;
  std::snprintf(buf, sizeof buf, R"("pb": {"type": "hydraulic.PressureSource", "params": {"p": %.17g}},)",
                P - kLine.R * Q0);
  if (b_pressure) comps += buf;
  std::snprintf(buf, sizeof buf, R"("qb": {"type": "hydraulic.FlowSource", "params": {"q": %.17g}},)", -Q0);
  if (!b_pressure) comps += buf;
  const std::string json = R"({"components": {)" + comps + R"("line": )" + Modal(form, "dissipative", 8, extra) +
                           R"(}, "connections": [[")" + (a_pressure ? "pa" : "qa") + R"(.a", "line.a"], [")" +
                           (b_pressure ? "pb" : "qb") + R"(.a", "line.b"]]})";
  const auto l = LinearizeNetlist(json, {}, {});
  const core::Network& net = *l.net.network;
  const double* y = l.sys.y.data();
  return {net.Evaluate(net.FindProbe("line.a.p"), 0, y, l.sys.yp.data()) -
              net.Evaluate(net.FindProbe("line.b.p"), 0, y, l.sys.yp.data()),
          net.Evaluate(net.FindProbe("line.a.q"), 0, y, l.sys.yp.data()),
          net.Evaluate(net.FindProbe("line.b.q"), 0, y, l.sys.yp.data())};
}

TEST(TransmissionLine, DcSteadyFlowIsExactWithTheStaticCorrection1106) {
  const double Q0 = 2e-5, dp = kLine.R * Q0;
  for (const std::string form : {"PQ", "QP", "PP", "QQ"}) {
    SCOPED_TRACE(form);
    const SteadyFlow s = Steady(form, "");
    EXPECT_NEAR(s.dp, dp, 1e-9 * dp);
    EXPECT_NEAR(s.qa, Q0, 1e-9 * Q0);
    EXPECT_NEAR(s.qb, -Q0, 1e-9 * Q0);
  }
  // Without it the mixed forms are off by the order of 1 - g_N, 1 - h_N. (QQ without it has no
  // series resistance R_c at its ends, so a pressure source at b is refused: see the structural test.)
  for (const std::string form : {"PQ", "QP"}) {
    SCOPED_TRACE(form);
    const SteadyFlow s = Steady(form, R"(, "static_correction": 0)");
    EXPECT_TRUE(std::abs(s.dp - dp) > 1e-2 * dp || std::abs(s.qa - Q0) > 1e-2 * Q0)
        << "dp " << s.dp << " vs " << dp << ", q_a " << s.qa;
  }
}

// Passivity (1.7, 1.10.6): with u the imposed port variables and y the others (both in the
// acausal convention, flow into the line), the power in is Re(u^H y) >= 0: H + H^H >= 0.
TEST(TransmissionLine, PassivityOfEveryFormOnTheImaginaryAxis1106) {
  for (const std::string form : {"PQ", "QP", "PP", "QQ"}) {
    for (const std::string friction : {"dissipative", "linear"}) {
      SCOPED_TRACE(form + " " + friction);
      const bool a_pressure = form == "PQ" || form == "PP";
      const bool b_pressure = form == "QP" || form == "PP" || form == "QQ";  // QQ: pressure at b through R_c
      const auto source = [](const std::string& name, bool pressure, const std::string& signal) {
        return "\"" + name + "\": {\"type\": \"" + (pressure ? "hydraulic.PressureSource" : "hydraulic.FlowSource") +
               "\"}, \"" + signal + "\": {\"type\": \"signal.Constant\", \"params\": {\"k\": 0}},";
      };
      const std::string json = R"({"components": {)" + source("sa", a_pressure, "ua") + source("sb", b_pressure, "ub") +
                               R"("line": )" + Modal(form, friction, 8) + R"(}, "connections": [["ua.y", "sa.)" +
                               (a_pressure ? "p_in" : "q_in") + R"("], ["ub.y", "sb.)" + (b_pressure ? "p_in" : "q_in") +
                               R"("], ["sa.a", "line.a"], ["sb.a", "line.b"]]})";
      const auto l = LinearizeNetlist(json, {"ua.y", "ub.y"},
                                      {a_pressure ? "line.a.q" : "line.a.p", b_pressure ? "line.b.q" : "line.b.p"});
      const std::vector<double> f = solvers::LogFrequencies(0.1, 3000.0, 300);
      const auto G = solvers::FrequencyResponse(l.sys, f);
      const double d[2] = {a_pressure ? std::sqrt(kLine.Z0) : 1.0 / std::sqrt(kLine.Z0),
                           b_pressure ? std::sqrt(kLine.Z0) : 1.0 / std::sqrt(kLine.Z0)};
      double worst = INFINITY;
      for (size_t i = 0; i < f.size(); ++i) {
        Eigen::Matrix2cd K;
        for (int r = 0; r < 2; ++r) {
          for (int c = 0; c < 2; ++c) K(r, c) = d[r] * G[i][r][c] * d[c];
        }
        const Eigen::Matrix2cd S = K + K.adjoint();
        const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd>(S).eigenvalues()(0);
        worst = std::min(worst, lmin / std::max(1.0, K.norm()));
      }
      EXPECT_GE(worst, -1e-9);
    }
  }
}

// Energy with the ports blocked decreases (1.10.6); mass: C dpi_0/dt = Q1 - Q2 in the Z form (exact).
TEST(TransmissionLine, EnergyDecaysWithBlockedPortsAndTheZFormConservesMass1106) {
  const int N = 6;
  std::string outputs = R"("outputs": ["line.pi_0")";
  for (int k = 1; k <= N; ++k) {
    outputs += ", \"line.pi_" + std::to_string(k) + "\", \"line.theta_" + std::to_string(k) + "\", \"line.w_" +
               std::to_string(k) + "\"";
  }
  outputs += "]";
  const auto net = testing::Load(R"({
    "components": {"line": )" + Modal("QQ", "dissipative", N, R"(, "p0": "50 bar", "q0": 1e-4)") + R"(},
    "connections": [],
    "simulation": {"t_end": 0.1, "rtol": 1e-8, "atol": 1e-8, "output_interval": 5e-4, "init": "given"},
    )" + outputs + "}");
  const auto& line = dynamic_cast<const hydraulic::ModalLine&>(net.network->component(0));
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double C = kLine.C, I = kLine.I;
  std::vector<double> E;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    double e = 0.0;
    for (int k = 1; k <= N; ++k) {
      const double pi = tr[3 * k - 2][i], th = tr[3 * k - 1][i], w = tr[3 * k][i];
      e += C / 4 * pi * pi + I / 4 * th * th + line.friction_resistance()[k - 1] / (4 * line.friction_rate()[k - 1]) * w * w;
    }
    E.push_back(e);
    EXPECT_NEAR(tr[0][i], tr[0][0], 1e-9 * std::abs(tr[0][0])) << "pi_0 (the mean pressure) at t = " << tr.t[i];
  }
  ASSERT_GT(E.front(), 0.0);
  for (size_t i = 1; i < E.size(); ++i) EXPECT_LE(E[i], E[i - 1] * (1 + 1e-6) + 1e-12 * E.front()) << "t = " << tr.t[i];
  EXPECT_LT(E.back(), 0.1 * E.front());

  // Mass: a flow source step Q into a, b blocked: C (pi_0(t) - pi_0(0)) = Q t.
  const auto fed = testing::Load(R"({
    "components": {
      "fs": {"type": "hydraulic.FlowSource", "params": {"q": 1e-5}},
      "line": )" + Modal("QQ", "dissipative", N, R"(, "p0": "50 bar")") + R"(
    },
    "connections": [["fs.a", "line.a"]],
    "simulation": {"t_end": 0.05, "rtol": 1e-9, "atol": 1e-9, "output_interval": 0.01, "init": "given"},
    "outputs": ["line.pi_0"]
  })");
  const auto tf = testing::Simulate(fed, testing::OptionsOf(fed));
  for (size_t i = 0; i < tf.t.size(); ++i) {
    EXPECT_NEAR(C * (tf[0][i] - tf[0][0]), 1e-5 * tf.t[i], 1e-7 * 1e-5 * 0.05) << "t = " << tf.t[i];
  }
}

struct Rejected {
  const char* name;
  std::string json;
  std::vector<std::string> expected;
};

TEST(TransmissionLine, StructuralRulesAreEnforcedAtLoadTime181) {
  const auto circuit = [](const std::string& comps, const std::string& conns) {
    return R"({"components": {)" + comps + R"(}, "connections": [)" + conns +
           R"(], "simulation": {"t_end": 0.01, "output_interval": 0.01}})";
  };
  const std::string fs = R"("fs": {"type": "hydraulic.FlowSource", "params": {"q": "1 L/min"}})";
  const std::string tank = R"("tank": {"type": "hydraulic.Tank"})";
  const std::string vol = R"("vol": {"type": "hydraulic.Volume", "params": {"V": "2 L"}})";
  const Rejected cases[] = {
      {"flow source at a PQ pressure-input end",
       circuit(fs + ", " + tank + R"(, "line": )" + Modal("PQ", "dissipative", 8), R"(["fs.a", "line.a"], ["line.b", "tank.a"])"),
       {"components.line: hydraulic.ModalLine 'line' port a (form PQ)", "flow source", "index 2",
        "put a hydraulic.Volume at this node", "choose form QP or QQ"}},
      {"the same without the static correction",
       circuit(fs + ", " + tank + R"(, "line": )" + Modal("PQ", "dissipative", 8, R"(, "static_correction": 0)"),
               R"(["fs.a", "line.a"], ["line.b", "tank.a"])"),
       {"port a (form PQ)", "index 2"}},
      {"blocked PP end",
       circuit(tank + R"(, "line": )" + Modal("PP", "linear", 4), R"(["tank.a", "line.a"])"),
       {"port b (form PP)", "is blocked", "choose form PQ or QQ"}},
      {"two PP lines in series",
       circuit(tank + R"(, "t2": {"type": "hydraulic.Tank"}, "l1": )" + Modal("PP", "dissipative", 4) + R"(, "l2": )" +
                   Modal("PP", "dissipative", 4),
               R"(["tank.a", "l1.a"], ["l1.b", "l2.a"], ["l2.b", "t2.a"])"),
       {"'l1' port b (form PP)", "'l2' port a (form PP)", "another flow-output port"}},
      {"lossless QQ end on a volume",
       circuit(vol + ", " + fs + R"(, "line": )" + Modal("QQ", "lossless", 4), R"(["vol.a", "line.a"], ["fs.a", "line.b"])"),
       {"port a (form QQ) imposes the pressure without feedthrough", "has a volume", "give the line friction"}},
      {"flow source at a lumped inductive end",
       circuit(fs + ", " + tank + R"(, "line": )" + LineParams("hydraulic.LumpedLine", "PQ", "", 10),
               R"(["fs.a", "line.a"], ["line.b", "tank.a"])"),
       {"hydraulic.LumpedLine 'line' port a (form PQ)", "index 2"}},
      {"pressure source at a lumped capacitive end",
       circuit(tank + ", " + fs + R"(, "line": )" + LineParams("hydraulic.LumpedLine", "QQ", "", 10),
               R"(["tank.a", "line.a"], ["fs.a", "line.b"])"),
       {"port a (form QQ) is a capacitive end", "pressure source", "choose form PQ or PP"}},
  };
  TempDir dir;
  for (const Rejected& c : cases) {
    std::filesystem::remove(dir.path() + "/out.csv");
    dir.Write("bad.json", c.json);
    const auto r = RunCli("run bad.json -o out.csv --quiet", dir.path());
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.out;
    for (const std::string& part : c.expected) EXPECT_NE(r.out.find(part), std::string::npos) << c.name << "\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv")) << c.name;
  }
  // Accepted: a volume between the flow source and the pressure-input end; the flow source at the flow-input end.
  dir.Write("good.json", circuit(fs + ", " + vol + R"(, "q2": {"type": "hydraulic.FlowSource", "params": {"q": "-1 L/min"}}, "line": )" +
                                     Modal("PQ", "dissipative", 8),
                                 R"(["fs.a", "vol.a", "line.a"], ["line.b", "q2.a"])"));
  auto r = RunCli("run good.json -o out.csv --quiet --init given", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  // A termination that contradicts the form (1.8.2) is a warning: a big volume at a flow-input end.
  dir.Write("warn.json", circuit(R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}}, "big": {"type": "hydraulic.Volume", "params": {"V": "10 L"}}, "line": )" +
                                     Modal("PQ", "dissipative", 8),
                                 R"(["src.a", "line.a"], ["line.b", "big.a"])"));
  r = RunCli("run warn.json -o out.csv --quiet", dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: components.line: hydraulic.ModalLine 'line' port b (form PQ) is a flow-input end, but "
                       "its termination looks low-impedance"),
            std::string::npos)
      << r.out;
}

// Lumped chains (1.9.4): the discrete eigenfrequencies, the -(w T)^2/(24 N^2) law, and friction.
TEST(LumpedLine, EigenfrequenciesOfTheStaggeredChains194) {
  const double T = kLine.T;
  const auto lossless = [](const std::string& form, int N) {
    return R"({"type": "hydraulic.LumpedLine", "params": {"L": 10, "r": "5 mm", "rho": 870, "nu": 1e-14, "beta": 1.5e9, "N": )" +
           std::to_string(N) + R"(, "form": ")" + form + R"("}})";
  };
  // Mixed chain, pressure at a, b blocked: w_k = (2N/T) sin((2k-1) pi / (4N)).
  for (int N : {4, 8, 10, 16}) {
    const auto poles = ComplexPoles(LinearizeNetlist(ClosedEnd(lossless("PQ", N)), {}, {}).sys);
    ASSERT_EQ(static_cast<int>(poles.size()), N);
    for (int k = 1; k <= 2; ++k) {
      const double w = 2 * kPi * poles[k - 1].f_n;
      const double lambda = (k - 0.5) * kPi;
      EXPECT_NEAR(w, 2 * N / T * std::sin((2 * k - 1) * kPi / (4 * N)), 1e-7 * w) << "N = " << N << ", k = " << k;
      const double error = w * T / lambda - 1.0, law = -lambda * lambda / (24.0 * N * N);
      EXPECT_NEAR(error / law, 1.0, 0.03) << "N = " << N << ", k = " << k;
      if (N == 10 && k == 1) {
        EXPECT_NEAR(error, -0.00103, 0.00001);  // 1.10.6: -0.103 %
      }
    }
  }
  // T-type (pressure at both ends) and Pi-type (both blocked): w_k = (2N/T) sin(k pi / (2N)).
  const int N = 10;
  const std::string tt = R"({
    "components": {"s1": {"type": "hydraulic.Tank"}, "s2": {"type": "hydraulic.Tank"}, "line": )" + lossless("PP", N) + R"(},
    "connections": [["s1.a", "line.a"], ["line.b", "s2.a"]]
  })";
  const std::string pi = R"({"components": {"line": )" + lossless("QQ", N) + R"(}, "connections": []})";
  for (const std::string& netlist : {tt, pi}) {
    const auto poles = ComplexPoles(LinearizeNetlist(netlist, {}, {}).sys);
    ASSERT_GE(poles.size(), 3u);
    for (int k = 1; k <= 3; ++k) {
      const double w = 2 * kPi * poles[k - 1].f_n;
      EXPECT_NEAR(w, 2 * N / T * std::sin(k * kPi / (2 * N)), 1e-7 * w) << "k = " << k;
    }
  }
}

TEST(LumpedLine, SteadyPressureDropLaminarTurbulentAndUnsteady) {
  // 1 L/s through 25 m of 20 mm pipe, nu = 1e-6: Re = 63662, Blasius f = 0.3164 Re^-1/4.
  const double Q = 1e-3, d = 0.02, L = 25.0, nu = 1e-6, rho = 870.0;
  const auto drop = [&](const std::string& friction, const std::string& unsteady) {
    const std::string json = R"({"components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
      "fs": {"type": "hydraulic.FlowSource", "params": {"q": -1e-3}},
      "line": {"type": "hydraulic.LumpedLine", "params": {"L": 25, "d": 0.02, "rho": 870, "nu": 1e-6, "beta": 1.5e9,
               "N": 6, "friction": ")" + friction + R"(", "unsteady": ")" + unsteady + R"("}}},
      "connections": [["src.a", "line.a"], ["fs.a", "line.b"]]})";
    const auto l = LinearizeNetlist(json, {}, {});
    const core::Network& net = *l.net.network;
    return l.sys.y[net.FindProbe("line.a.p").index] - l.sys.y[net.FindProbe("line.b.p").index];
  };
  const double A = kPi * d * d / 4, v = Q / A, re = v * d / nu;
  const double turbulent = 0.3164 * std::pow(re, -0.25) * L / d * rho * v * v / 2;
  const double laminar = 128 * rho * nu * L * Q / (kPi * std::pow(d, 4));
  EXPECT_NEAR(drop("turbulent", "none"), turbulent, 1e-9 * turbulent);
  EXPECT_NEAR(drop("laminar", "none"), laminar, 1e-9 * laminar);
  EXPECT_NEAR(drop("laminar", "trikha"), laminar, 1e-9 * laminar);
}

}  // namespace
}  // namespace hydromech
