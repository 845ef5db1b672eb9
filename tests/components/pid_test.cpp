// signal.PID in closed loops with closed-form responses: a PI controller whose zero
// cancels the pole of a first-order hydraulic plant, the saturated phase with
// back-calculation anti-windup, and the filtered derivative on a ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "components/signal/pid.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

// Plant: pressure source -> laminar restriction G -> volume V: P(s)/U(s) = 1/(tau s + 1),
// tau = V/(G beta) = 1e-3/(1e-11 * 1.8e9) = 55.6 ms. The PID drives the source pressure and
// measures the volume pressure with sensor.Pressure; the set point steps by 50 bar at 0.1 s.
constexpr double kTau = 1e-3 / (1e-11 * 1.8e9), kStep = 50e5, kTStep = 0.1;

std::string Loop(const std::string& pid_params) {
  return R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "r": {"type": "signal.Step", "params": {"height": "50 bar", "t_step": 0.1}},
      "pid": {"type": "signal.PID", "params": )" +
         pid_params + R"(},
      "src": {"type": "hydraulic.PressureSource"},
      "R": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
      "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
      "sens": {"type": "sensor.Pressure"}},
    "connections": [["r.y", "pid.r"], ["sens.p", "pid.m"], ["pid.y", "src.p_in"], ["src.a", "R.a"],
                    ["R.b", "vol.a", "sens.a"]],
    "simulation": {"t_end": 0.6, "rtol": 1e-9, "atol": 1e-9, "output_interval": "2 ms"},
    "outputs": ["vol.a.p", "pid.y", "pid.I"]})";
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// PI with ki = kp/tau: the open loop is kp/(tau s), the closed loop first order with
// time constant tau/kp: p = r (1 - exp(-kp (t - t_step)/tau)).
TEST(Pid, PiStepResponseOfAFirstOrderLoop) {
  for (double kp : {1.0, 3.0}) {
    const auto net = testing::Load(Loop(R"({"kp": )" + Number(kp) + R"(, "ki": )" + Number(kp / kTau) + "}"));
    const auto tr = testing::Simulate(net, testing::OptionsOf(net));
    double worst = 0.0;
    for (size_t i = 0; i < tr.t.size(); ++i) {
      const double tau = tr.t[i] - kTStep;
      const double exact = tau > 0.0 ? kStep * (1.0 - std::exp(-kp * tau / kTau)) : 0.0;
      worst = std::max(worst, std::abs(tr[0][i] - exact));
      // The integral part: I = (kp/tau) integral of e = integral of p' = p (tau p' = kp e).
      EXPECT_NEAR(tr[2][i], exact, 1e-5 * kStep) << tr.t[i];
    }
    std::printf("PI loop kp = %g: max |p - closed form| = %.3e bar\n", kp, worst / 1e5);
    EXPECT_LT(worst, 1e-5 * kStep) << "kp = " << kp;
  }
}

// Tracking mode: enable false until 0.3 s. Meanwhile the integral stays at I0 (the
// steady state starts there: an integrator of a gated error would have none) and the output
// is kp e + I0; from 0.3 s the PI loop runs, a first-order closed loop from its state then.
TEST(Pid, EnableInputHoldsTheIntegralAtI0UntilEnabled) {
  std::string text = Loop(R"({"kp": 1, "ki": )" + Number(1.0 / kTau) + R"(, "I0": 1e6})");
  text.replace(text.find(R"("src": {)"), 0,
               R"("en": {"type": "signal.Step", "params": {"height": 1, "t_step": 0.3}}, )");
  text.replace(text.find(R"(["r.y", "pid.r"])"), 0, R"(["en.y", "pid.enable"], )");
  text.replace(text.find(R"("t_end": 0.6)"), 12, R"("t_end": 0.8)");
  const auto net = testing::Load(text);
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // Before 0.3 s: I = I0; the plant follows the output kp (r - p) + I0 as a first-order lag.
  for (size_t i = 0; i < tr.t.size() && tr.t[i] < 0.3; ++i) EXPECT_NEAR(tr[2][i], 1e6, 1e-3) << tr.t[i];
  // Held: p -> (kp r + I0)/(1 + kp) = 30 bar. After, with kp = 1 and ki = kp/tau: z = I - p
  // decays as z0 exp(-s/tau) and d = p - r = (d0 + z0 s/tau) exp(-s/tau), s = t - 0.3 s,
  // d0 = z0 = -20 bar: both start from I = I0.
  size_t k0 = 0;
  while (tr.t[k0] < 0.3 - 1e-12) ++k0;
  const double p0 = tr[0][k0];  // 30 bar less the lag's remainder after 7 time constants
  EXPECT_NEAR(p0, 30e5, 0.05e5);
  for (size_t i = k0 + 1; i < tr.t.size(); ++i) {
    const double s = (tr.t[i] - 0.3) / kTau, z0 = 1e6 - p0, d0 = p0 - kStep;
    EXPECT_NEAR(tr[0][i], kStep + (d0 + z0 * s) * std::exp(-s), 1e-4 * kStep) << tr.t[i];
    EXPECT_NEAR(tr[2][i] - tr[0][i], z0 * std::exp(-s), 1e-4 * kStep) << tr.t[i];
  }
  EXPECT_NEAR(tr[0].back(), kStep, 1e-3 * kStep);
}

// Output limit 55 bar: the step asks for kp * 50 bar = 150 bar, so the output sits at the
// limit and the plant follows its open-loop response to 55 bar exactly. Back-calculation
// keeps the integral bounded; without it (Tt = inf) it winds up and the pressure overshoots.
TEST(Pid, SaturationWithBackCalculationAntiWindup) {
  const double kp = 3.0, ki = kp / kTau, y_max = 55e5;
  const std::string base = R"({"kp": )" + Number(kp) + R"(, "ki": )" + Number(ki) + R"(, "y_max": "55 bar")";
  const auto run = [&](const std::string& extra) {
    const auto net = testing::Load(Loop(base + extra + "}"));
    return testing::Simulate(net, testing::OptionsOf(net));
  };
  const auto aw = run("");                     // Tt = Ti = kp/ki = tau
  const auto wound = run(R"(, "Tt": 1e30)");  // effectively no anti-windup
  int saturated = 0;
  double peak_aw = 0.0, peak_wound = 0.0;
  for (size_t i = 0; i < aw.t.size(); ++i) {
    const double tau = aw.t[i] - kTStep;
    EXPECT_LE(aw[1][i], y_max);
    if (tau > 0.0 && y_max - aw[1][i] < 1e-9 * y_max) {
      ++saturated;
      EXPECT_NEAR(aw[0][i], y_max * (1.0 - std::exp(-tau / kTau)), 1e-5 * kStep) << aw.t[i];
    }
    peak_aw = std::max(peak_aw, aw[0][i]);
    peak_wound = std::max(peak_wound, wound[0][i]);
  }
  std::printf("saturated PI: %d output times at the limit; peak %.3f bar with anti-windup, %.3f bar without\n",
              saturated, peak_aw / 1e5, peak_wound / 1e5);
  EXPECT_GT(saturated, 10);
  EXPECT_LT(peak_aw, 50.5e5);      // at most 1 % overshoot
  EXPECT_GT(peak_wound, peak_aw + 1e5);
  EXPECT_NEAR(aw[0].back(), kStep, 1e-4 * kStep);  // integral action: no offset
}

// Derivative only, on a ramp error of slope a: y = kd a (1 - exp(-(t - t0)/Tf)) during
// the ramp and kd a exp(-(t - t1)/Tf) after it.
TEST(Pid, FilteredDerivativeOfARamp) {
  const double kd = 0.5, Tf = 0.05, a = 2.0, t0 = 0.1, t1 = 0.6;
  const auto net = testing::Load(R"({
    "components": {
      "r": {"type": "signal.Ramp", "params": {"height": 1.0, "duration": 0.5, "t_start": 0.1}},
      "m": {"type": "signal.Constant", "params": {"k": 0}},
      "pid": {"type": "signal.PID", "params": {"kp": 0, "kd": 0.5, "Tf": 0.05}}},
    "connections": [["r.y", "pid.r"], ["m.y", "pid.m"]],
    "simulation": {"t_end": 1.0, "rtol": 1e-9, "atol": 1e-9, "output_interval": "5 ms"},
    "outputs": ["pid.y"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double t = tr.t[i];
    double exact = 0.0;
    if (t > t0 && t <= t1) exact = kd * a * (1.0 - std::exp(-(t - t0) / Tf));
    if (t > t1) exact = kd * a * (1.0 - std::exp(-(t1 - t0) / Tf)) * std::exp(-(t - t1) / Tf);
    EXPECT_NEAR(tr[0][i], exact, 1e-6) << "t = " << t;
  }
}

TEST(Pid, ParametersAndDefaults) {
  const auto make = [](const std::map<std::string, double>& reals) {
    core::GivenValues v;
    v.reals = reals;
    return signal::Pid(core::BuildParameters(signal::Pid::kDeclaration, "pid", "components.pid", v));
  };
  EXPECT_DOUBLE_EQ(make({{"kp", 2.0}, {"ki", 4.0}}).tracking_time(), 0.5);  // Ti
  EXPECT_DOUBLE_EQ(make({{"kp", 2.0}, {"ki", 4.0}, {"kd", 0.1}, {"Tf", 0.01}}).tracking_time(),
                   std::sqrt(0.5 * 0.05));  // sqrt(Ti Td)
  EXPECT_DOUBLE_EQ(make({{"kp", 2.0}, {"ki", 4.0}, {"Tt", 0.3}}).tracking_time(), 0.3);
  const auto error = [&](const std::map<std::string, double>& reals) {
    try {
      make(reals);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::vector<std::pair<std::map<std::string, double>, std::string>> bad = {
      {{{"kd", 0.1}}, "components.pid.params.Tf: a derivative part (kd != 0) needs a filter time constant"},
      {{{"kd", 0.1}, {"Tf", 0.0}}, "components.pid.params.Tf: must be positive"},
      {{{"kp", 0.0}, {"ki", 1.0}, {"y_max", 1.0}}, "components.pid.params.Tt: give the tracking time constant"},
      {{{"kp", 2.0}, {"ki", 4.0}, {"Tt", 0.0}}, "components.pid.params.Tt: must be positive"},
      {{{"y_min", 1.0}, {"y_max", 1.0}}, "components.pid.params.y_max: must be above y_min"},
  };
  for (const auto& [reals, want] : bad) EXPECT_NE(error(reals).find(want), std::string::npos) << error(reals);
  // Residual: with ki = 0 the integral part is the constant bias I0.
  const signal::Pid p = make({{"kp", 2.0}, {"I0", 0.5}});
  const double y[6] = {3.0, 1.0, 5.0, 0.0, 0.7, 1.5}, yp[6] = {};  // r, m, y, enable (open), I, x_f
  double f[6];
  p.EvalResidual(0.0, false, nullptr, y, yp, f);
  EXPECT_DOUBLE_EQ(f[2], 5.0 - (2.0 * 2.0 + 0.7));  // output: y - (kp e + I)
  EXPECT_DOUBLE_EQ(f[4], 0.7 - 0.5);                // I = I0
  EXPECT_DOUBLE_EQ(f[5], 1.5 - 2.0);                // no derivative part: x_f = e
}

}  // namespace
}  // namespace hydromech
