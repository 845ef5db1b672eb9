// hydraulic.ReliefValve (static, docs/hydraulic-laws.md) and
// hydraulic.ReliefValveDynamic (poppet, docs/hydraulic-laws.md): the static area law, its
// sizing options, pressure limiting through the solver with the cracking
// pressure from a signal (the prime-application valve 10 of fig. 2.2), and the
// poppet's spring balance, natural frequency, stroke stops and agreement with
// the static valve of the same p_range = k x_max / A_s.
#include "components/hydraulic/relief_valve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "component_eval.hpp"
#include "components/hydraulic/orifice.hpp"
#include "components/hydraulic/relief_valve_dynamic.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using hydraulic::OrificeFlow;
using testing::ExpectRejected;
using testing::MakeComponent;
using testing::Residual;

constexpr double kRho = 876.0, kMu = 876.0 * 46e-6, kCd = 0.611, kDelta = 0.137;
constexpr const char* kOil = R"("fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}})";

// The orifice law itself is checked against (3.99)-(3.100) and fig. 3.10 in orifice_test.cpp;
// here it is the known-good primitive under the area laws of the valves.
double Q(double dp, double area) { return OrificeFlow(dp, area, kRho, kMu, kCd, kDelta); }

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TEST(ReliefValve, StaticCharacteristicIsTheLinearAreaLaw) {
  const double a_max = 1e-5, a_leak = 1e-11;
  const auto v = MakeComponent<hydraulic::ReliefValve>(
      {{{"p_crack", 100e5}, {"p_full", 110e5}, {"A_max", a_max}, {"A_leak", a_leak}}, {}, {}});
  const auto q_at = [&](double pa, double pb) { return Residual(v, {pa, pb})[0]; };
  // Closed: leakage only, a laminar-turbulent orifice of A_leak.
  EXPECT_NEAR(q_at(50e5, 0.0), Q(50e5, a_leak), 1e-12 * Q(50e5, a_leak));
  EXPECT_NEAR(q_at(99.9e5, 0.0), Q(99.9e5, a_leak), 1e-12 * Q(99.9e5, a_leak));
  // Half way through the range: half the area (the smoothing 3.2a is symmetric).
  EXPECT_NEAR(q_at(105e5, 0.0), Q(105e5, a_leak + 0.5 * (a_max - a_leak)), 1e-12);
  // Linear in between (outside the smoothing zones f/2 = 0.5 % of the range).
  for (double x : {0.1, 0.3, 0.7, 0.9}) {
    const double f = 0.01, xs = 2.0 / (2.0 - f) * x + f / (2.0 * f - 4.0);
    const double p = 100e5 + x * 10e5;
    EXPECT_NEAR(q_at(p, 0.0), Q(p, a_leak + xs * (a_max - a_leak)), 1e-12) << x;
  }
  // Fully open above p_full; differential control: only p_a - p_b counts.
  EXPECT_NEAR(q_at(150e5, 0.0), Q(150e5, a_max), 1e-12);
  EXPECT_NEAR(q_at(160e5, 10e5), Q(150e5, a_max), 1e-12);
  EXPECT_NEAR(q_at(105e5, 50e5), Q(55e5, a_leak), 1e-15);
  // Monotone in the inlet pressure.
  double last = -1.0;
  for (double p = 90e5; p < 120e5; p += 0.1e5) {
    const double q = q_at(p, 0.0);
    EXPECT_GT(q, last) << p;
    last = q;
  }
}

TEST(ReliefValve, SizedFromNominalFlowOrGradient) {
  const double q_nom = 40.0 / 60000.0;
  const auto a = MakeComponent<hydraulic::ReliefValve>({{{"p_crack", 100e5}, {"q_nom", q_nom}}, {}, {}});
  EXPECT_NEAR(a.law().p_range, 5e5, 1e-6);  // default 5 % of p_crack
  EXPECT_NEAR(Residual(a, {105e5, 0.0})[0], q_nom, 1e-9 * q_nom);
  // Pressure-flow gradient: p_range = q_nom / gradient.
  const auto g = MakeComponent<hydraulic::ReliefValve>(
      {{{"p_crack", 100e5}, {"q_nom", q_nom}, {"gradient", q_nom / 8e5}}, {}, {}});
  EXPECT_NEAR(g.law().p_range, 8e5, 1e-6);
  EXPECT_NEAR(Residual(g, {108e5, 0.0})[0], q_nom, 1e-9 * q_nom);
  // Gauge control reads p_a alone.
  const auto gauge = MakeComponent<hydraulic::ReliefValve>(
      {{{"p_crack", 100e5}, {"A_max", 1e-5}}, {{"control", "gauge"}}, {}});
  EXPECT_NEAR(Residual(gauge, {110e5, 20e5})[0], Q(90e5, 1e-5), 1e-12);
  EXPECT_THROW(MakeComponent<hydraulic::ReliefValve>({{{"p_crack", 100e5}}, {}, {}}), core::InputError);
  EXPECT_THROW(MakeComponent<hydraulic::ReliefValve>({{{"A_max", 1e-5}}, {}, {}}), core::InputError);
}

// A flow source (a 20 l/min pump far below its compensator setting, no leakage) feeding
// 0.5 L that only the relief valve drains to the tank (cracking at 80 bar,
// 4 bar range): the pressure rises and is limited where the valve passes the pump flow.
constexpr double kPumpFlow = 20.0 / 60000.0, kReliefAmax = 1e-5;
netlists::LoadedNetlist PumpIntoRelief(const std::string& rv_params, const std::string& more_components,
                                       const std::string& more_connections) {
  return testing::Load(std::string("{") + kOil + R"(,
    "components": {
      "pump": {"type": "hydraulic.Pump", "params": {"q_max": "20 l/min", "p_set": "1000 bar", "G_leak": 0}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "0.5 L", "p0": 0}},
      "rv": {"type": "hydraulic.ReliefValve", "params": {"p_range": "4 bar", "A_max": 1e-5)" + rv_params + R"(}},
      "tank": {"type": "hydraulic.Tank"})" + more_components + R"(
    },
    "connections": [["pump.p", "vol.a", "rv.a"], ["pump.t", "rv.b", "tank.a"])" + more_connections + R"(],
    "simulation": {"t_end": 1.0, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["vol.a.p", "rv.a.q"]
  })");
}
// Steady state from the static law (smoothing f, 3.2a; f = 0: linear): the pressure at
// which the area A(p) passes the pump flow, by bisection.
double SettlingPressure(double f) {
  double lo = 80e5, hi = 84e5;
  for (int i = 0; i < 100; ++i) {
    const double p = 0.5 * (lo + hi), x = (p - 80e5) / 4e5;
    const double xs = 2.0 / (2.0 - f) * x + f / (2.0 * f - 4.0);
    (Q(p, 1e-6 * kReliefAmax + xs * (kReliefAmax - 1e-6 * kReliefAmax)) < kPumpFlow ? lo : hi) = p;
  }
  return lo;
}

// The cracking pressure comes from a signal (the electrically set valve 10).
TEST(ReliefValve, LimitsThePressureAtTheSignalSetting) {
  const auto net = PumpIntoRelief("", R"(, "set": {"type": "signal.Constant", "params": {"k": 80e5}})",
                                  R"(, ["set.y", "rv.p_set"])");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // The pressure first rises as q_in beta / V, then settles.
  const double rise = kPumpFlow * 1.8e9 / 0.5e-3 * 0.005;
  EXPECT_NEAR(tr[0][5], rise, 1e-4 * rise);
  EXPECT_NEAR(tr[0].back(), SettlingPressure(0.01), 1.0);
  EXPECT_NEAR(tr[1].back(), kPumpFlow, 1e-6 * kPumpFlow);
}

// f = 0: the exact linear area law, its seat and full opening as events. The valve leaves
// its seat (an event where the opening leaves 0) and settles where the linear law passes q_in.
TEST(ReliefValve, ExactClampWithEventsAtTheSeat) {
  const auto net = PumpIntoRelief(R"(, "p_crack": "80 bar", "f": 0)", "", "");
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, testing::OptionsOf(net), &stats);
  EXPECT_GE(stats.events, 1);
  EXPECT_NEAR(tr[0].back(), SettlingPressure(0.0), 1.0);
  EXPECT_NEAR(tr[1].back(), kPumpFlow, 1e-6 * kPumpFlow);
}

std::string PoppetNetlist(const std::string& pa, const std::string& extra, double t_end = 0.05) {
  return std::string("{") + kOil + R"(,
    "components": {
      "pa": {"type": "hydraulic.PressureSource")" + pa + R"(},
      "rv": {"type": "hydraulic.ReliefValveDynamic",
             "params": {"d_s": "8 mm", "p_crack": "100 bar", "k": 5e4, "m": 0.02, "x_max": "1 mm")" + extra + R"(}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["pa.a", "rv.a"], ["rv.b", "tank.a"]],
    "simulation": {"t_end": )" + std::to_string(t_end) + R"(, "rtol": 1e-9, "atol": 1e-9, "output_interval": "10 us"},
    "outputs": ["rv.x", "rv.v", "rv.a.q"]
  })";
}

constexpr double kSeat = std::numbers::pi / 4.0 * 8e-3 * 8e-3;

TEST(ReliefValveDynamic, StaticLiftIsTheSpringBalance) {
  // x_eq = A_s (dp - p_crack) / k  (docs/hydraulic-laws.md, no flow force), q = OrificeFlow(dp, pi d_s x).
  for (double dp : {102e5, 105e5, 108e5}) {
    const auto net = testing::Load(PoppetNetlist(R"(, "params": {"p": )" + std::to_string(dp) + "}", ""));
    auto opt = testing::OptionsOf(net);
    opt.t_end = 1e-3;
    const auto tr = testing::Simulate(net, opt);
    const double x_eq = kSeat * (dp - 100e5) / 5e4;
    EXPECT_NEAR(tr[0][0], x_eq, 1e-9) << dp;
    const double a = std::numbers::pi * 8e-3 * x_eq;
    EXPECT_NEAR(tr[2][0], Q(dp, a + 1e-6 * std::numbers::pi * 8e-3 * 1e-3), 1e-6 * Q(dp, a)) << dp;
  }
}

TEST(ReliefValveDynamic, RingsAtItsNaturalFrequency) {
  // A pressure step inside the regulation range with light damping (zeta = 0.02):
  // the lift rings at w_d = w_n sqrt(1 - zeta^2), w_n = sqrt(k / m_eq), m_eq = m + m_spring/3.
  const double k = 5e4, m_eq = 0.02 + 0.009 / 3.0, wn = std::sqrt(k / m_eq), zeta = 0.02;
  const double b = 2.0 * zeta * std::sqrt(k * m_eq);
  const auto net = testing::Load(std::string("{") + kOil + R"(,
    "components": {
      "step": {"type": "signal.Step", "params": {"offset": 103e5, "height": 2e5, "t_step": 0.001}},
      "pa": {"type": "hydraulic.PressureSource"},
      "rv": {"type": "hydraulic.ReliefValveDynamic",
             "params": {"d_s": "8 mm", "p_crack": "100 bar", "k": 5e4, "m": 0.02, "m_spring": 0.009, "x_max": "1 mm",
                        "b": )" + Num(b) + R"(}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["step.y", "pa.p_in"], ["pa.a", "rv.a"], ["rv.b", "tank.a"]],
    "simulation": {"t_end": 0.03, "rtol": 1e-9, "atol": 1e-9, "output_interval": "2 us"},
    "outputs": ["rv.x"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double x_eq = kSeat * 5e5 / k;
  std::vector<double> crossings;  // upward crossings of x_eq after the step, interpolated
  for (size_t i = 1; i < tr.t.size(); ++i) {
    if (tr.t[i - 1] > 0.001 && tr[0][i - 1] < x_eq && tr[0][i] >= x_eq) {
      const double w = (x_eq - tr[0][i - 1]) / (tr[0][i] - tr[0][i - 1]);
      crossings.push_back(tr.t[i - 1] + w * (tr.t[i] - tr.t[i - 1]));
    }
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(2.0 * std::numbers::pi / period, wd, 1e-3 * wd);
  // Logarithmic decrement: successive peaks of x - x_eq shrink by exp(-2 pi zeta / sqrt(1 - zeta^2)).
  std::vector<double> peaks;
  for (size_t c = 0; c + 1 < crossings.size(); ++c) {
    double peak = 0.0;
    for (size_t i = 0; i < tr.t.size(); ++i) {
      if (tr.t[i] > crossings[c] && tr.t[i] < crossings[c + 1]) peak = std::max(peak, tr[0][i] - x_eq);
    }
    peaks.push_back(peak);
  }
  const double ratio = std::pow(peaks.back() / peaks.front(), 1.0 / (peaks.size() - 1));
  EXPECT_NEAR(ratio, std::exp(-2.0 * std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta)), 2e-3);
}

TEST(ReliefValveDynamic, StrokeIsLimitedByTheStop) {
  // 30 bar over the cracking pressure wants x = 3 x_max: the stop holds it at x_max
  // plus the penetration (A_s dp - k (x_max + x_pre))/K_c.
  const auto net = testing::Load(PoppetNetlist(R"(, "params": {"p": 130e5})", ""));
  auto opt = testing::OptionsOf(net);
  opt.t_end = 1e-3;
  const auto tr = testing::Simulate(net, opt);
  const double excess = kSeat * 30e5 - 5e4 * 1e-3;
  EXPECT_NEAR(tr[0][0], 1e-3 + excess / 1e8 + 0.5e-6, 1e-8);
}

// stop_width = 0: the exact stops as events. At the stroke end the lift is x_max plus the
// penetration alone (no half smoothing width), held by the stop and the spring together:
// (A_s dp - k (x_max + x_pre)) / (K_c + k); between the stops the spring balance.
TEST(ReliefValveDynamic, ExactStopsAsEvents) {
  const double excess = kSeat * 30e5 - 5e4 * 1e-3;
  for (const auto& [dp, x_expected] : {std::pair{130e5, 1e-3 + excess / (1e8 + 5e4)}, std::pair{105e5, kSeat * 5e5 / 5e4}}) {
    const auto net =
        testing::Load(PoppetNetlist(R"(, "params": {"p": )" + std::to_string(dp) + "}", R"(, "stop_width": 0)"));
    auto opt = testing::OptionsOf(net);
    opt.t_end = 1e-3;
    const auto tr = testing::Simulate(net, opt);
    EXPECT_NEAR(tr[0][0], x_expected, 1e-12) << dp;
  }
  // Cracking from the seat: a pressure ramp through p_crack lifts the poppet off (an event).
  const auto net = testing::Load(std::string("{") + kOil + R"(,
    "components": {
      "ramp": {"type": "signal.Table", "params": {"points": [[0, 95e5], [0.02, 105e5]]}},
      "pa": {"type": "hydraulic.PressureSource"},
      "rv": {"type": "hydraulic.ReliefValveDynamic",
             "params": {"d_s": "8 mm", "p_crack": "100 bar", "k": 5e4, "m": 0.02, "x_max": "1 mm", "stop_width": 0}},
      "tank": {"type": "hydraulic.Tank"}
    },
    "connections": [["ramp.y", "pa.p_in"], ["pa.a", "rv.a"], ["rv.b", "tank.a"]],
    "simulation": {"t_end": 0.04, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms"},
    "outputs": ["rv.x"]
  })");
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, testing::OptionsOf(net), &stats);
  EXPECT_GE(stats.events, 1);
  EXPECT_LT(tr[0][5], 0.0);                                // seated at 97.5 bar: only the seat compliance
  EXPECT_NEAR(tr[0].back(), kSeat * 5e5 / 5e4, 1e-3 * kSeat * 5e5 / 5e4);  // lifted to the balance at 105 bar
}

// The poppet valve and the static valve with the same characteristic
// (A_max = pi d_s x_max, p_range = k x_max / A_s) relieve the same flow at nearly
// the same pressure.
TEST(ReliefValveDynamic, AgreesWithTheStaticValveInSteadyFlow) {
  const double q_in = 10.0 / 60000.0, p_range = 5e4 * 1e-3 / kSeat, a_max = std::numbers::pi * 8e-3 * 1e-3;
  const auto steady = [&](const std::string& valve) {
    const auto net = testing::Load(std::string("{") + kOil + R"(,
      "components": {
        "pump": {"type": "hydraulic.Pump", "params": {"q_max": )" + Num(q_in) + R"(, "p_set": "1000 bar", "G_leak": 0}},
        "vol": {"type": "hydraulic.Volume", "params": {"V": "0.1 L", "p0": "101 bar"}},
        "rv": )" + valve + R"(,
        "tank": {"type": "hydraulic.Tank"}
      },
      "connections": [["pump.p", "vol.a", "rv.a"], ["pump.t", "rv.b", "tank.a"]],
      "simulation": {"t_end": 1e-3, "output_interval": 1e-3},
      "outputs": ["vol.a.p"]
    })");
    return testing::Simulate(net, testing::OptionsOf(net))[0][0];
  };
  const double p_dyn = steady(R"({"type": "hydraulic.ReliefValveDynamic",
      "params": {"d_s": "8 mm", "p_crack": "100 bar", "k": 5e4, "m": 0.02, "x_max": "1 mm", "x0": "0.1 mm"}})");
  const double p_static = steady(R"({"type": "hydraulic.ReliefValve", "params": {"p_crack": "100 bar", "p_range": )" +
                                 Num(p_range) + R"(, "A_max": )" + Num(a_max) + R"(, "f": 0}})");
  EXPECT_GT(p_dyn, 100e5);
  EXPECT_LT(p_dyn, 100e5 + p_range);
  EXPECT_NEAR(p_dyn, p_static, 1e-4 * p_range);
}

// Neither p_crack nor the input p_set: rejected once the connections are known.
void ExpectCrackingPressureNeeded(core::ComponentBase& v, int p_set) {
  try {
    v.CheckConnections();
    ADD_FAILURE() << "accepted without p_crack or p_set";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.c.params.p_crack: give p_crack, or connect the input 'p_set'"),
              std::string::npos)
        << e.what();
  }
  v.SetConnected(p_set, true);
  EXPECT_NO_THROW(v.CheckConnections());
}

// At most one of p_range, p_full, gradient; exactly one of A_max, d, q_nom (declared
// alternatives); the cracking pressure from p_crack or the input p_set, checked once the
// connections are known (Start).
TEST(ReliefValve, ParameterAlternativesAreChecked) {
  using hydraulic::ReliefValve;
  ExpectRejected<ReliefValve>({{{"p_crack", 100e5}, {"p_range", 4e5}, {"p_full", 104e5}, {"A_max", 1e-5}}, {}, {}},
                              "components.c.params.p_range: give p_range, or p_full, or gradient, not both p_range "
                              "and p_full");
  ExpectRejected<ReliefValve>({{{"p_crack", 100e5}, {"gradient", 1e-10}, {"A_max", 1e-5}}, {}, {}},
                              "components.c.params.gradient: needs q_nom");
  ExpectRejected<ReliefValve>({{{"p_crack", 100e5}, {"p_full", 99e5}, {"A_max", 1e-5}}, {}, {}},
                              "components.c.params.p_full: the regulation range must be positive");
  ExpectRejected<ReliefValve>({{{"p_range", 4e5}, {"q_nom", 1e-4}}, {}, {}},
                              "components.c.params.q_nom: needs a positive full-open pressure drop");
  ExpectRejected<ReliefValve>({{{"p_crack", 100e5}, {"A_max", 1e-5}}, {{"control", "absolute"}}, {}},
                              "components.c.params.control: expected one of \"differential\", \"gauge\"");
  auto rv = MakeComponent<ReliefValve>({{{"p_range", 4e5}, {"A_max", 1e-5}}, {}, {}});
  ExpectCrackingPressureNeeded(rv, ReliefValve::kSet.index);
  auto rvd =
      MakeComponent<hydraulic::ReliefValveDynamic>({{{"d_s", 8e-3}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}}, {}, {}});
  ExpectCrackingPressureNeeded(rvd, hydraulic::ReliefValveDynamic::kSet.index);
}

TEST(ReliefValveDynamic, ParameterChecks) {
  using hydraulic::ReliefValveDynamic;
  const auto with = [](const std::string& name, double value) {
    core::GivenValues v{{{"d_s", 8e-3}, {"p_crack", 100e5}, {"k", 5e4}, {"m", 0.02}, {"x_max", 1e-3}}, {}, {}};
    v.reals[name] = value;
    return v;
  };
  ExpectRejected<ReliefValveDynamic>(with("alpha", 2.0), "components.c.params.alpha: must lie in (0, 1.5708) rad");
  ExpectRejected<ReliefValveDynamic>(with("m", 0.0), "components.c.params.m: the moving mass m + m_spring/3");
  core::GivenValues spring_mass = with("m", 0.0);
  spring_mass.reals["m_spring"] = 0.06;  // a massless poppet moves a third of the spring
  EXPECT_NO_THROW(MakeComponent<ReliefValveDynamic>(spring_mass));
  ExpectRejected<ReliefValveDynamic>(with("b", -1.0), "components.c.params.b: must not be negative");
  ExpectRejected<ReliefValveDynamic>(with("A_leak", 1.0),
                                     "components.c.params.A_leak: must be below the full-open area");
}

}  // namespace
}  // namespace hydromech
