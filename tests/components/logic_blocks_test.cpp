// The logic and control blocks (signal.Derivative, Comparator, OnDelay, Pulse, SRLatch,
// And, Or, Not, Switch, Product, RateLimiter), each simulated from tables and ramps: the switching
// times to round-off (the time each output spends high, integrated exactly; see
// tests/logic_support.hpp), the values between them, and the start in "init": "steady".
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "component_eval.hpp"
#include "components/signal/comparator.hpp"
#include "components/signal/on_delay.hpp"
#include "logic_support.hpp"

namespace hydromech {
namespace {

using testing::High;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A boolean from a "hold" table: [[t, 0 or 1], ...].
std::string Hold(const std::string& name, const std::string& points) {
  return R"(")" + name + R"(": {"type": "signal.Table", "params": {"interpolation": "hold", "points": )" + points +
         "}}";
}

// y = k s/(T s + 1) u on a ramp of slope a from t = 0.1 to 1.1: y = k a (1 - exp(-(t - 0.1)/T)),
// then the decay exp(-(t - 1.1)/T). The steady start has x = u (y = 0).
TEST(LogicDerivative, RampResponseOfTheFilteredDerivative) {
  const double a = 2.0, k = 0.5, T = 0.02;
  const auto r = testing::RunLogic(
      R"("u": {"type": "signal.Ramp", "params": {"height": 2, "duration": 1, "t_start": 0.1, "offset": 3}},
         "d": {"type": "signal.Derivative", "params": {"T": "20 ms", "k": 0.5}})",
      R"(["u.y", "d.u"])", {"d.y", "d.x"}, {}, 1.3);
  EXPECT_EQ(r["d.x"].front(), 3.0);  // steady: x = u
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    const double t = r.tr.t[i];
    const double rise = k * a * (1.0 - std::exp(-(std::min(t, 1.1) - 0.1) / T));
    const double want = t < 0.1 ? 0.0 : t <= 1.1 ? rise : rise * std::exp(-(t - 1.1) / T);
    EXPECT_NEAR(r["d.y"][i], want, 1e-5) << "t = " << t;
  }
}

TEST(LogicDerivative, GivenStartValue) {
  const auto r = testing::RunLogic(R"("u": {"type": "signal.Constant", "params": {"k": 1}},
         "d": {"type": "signal.Derivative", "params": {"T": 0.1, "x0": 0.5}})",
                                   R"(["u.y", "d.u"])", {"d.y"}, {}, 0.5, "given");
  for (size_t i = 0; i < r.tr.t.size(); ++i) {  // y = (u - x)/T, u - x = 0.5 exp(-t/T)
    EXPECT_NEAR(r["d.y"][i], 5.0 * std::exp(-r.tr.t[i] / 0.1), 1e-5) << "t = " << r.tr.t[i];
  }
}

// u rises linearly to 1 at t = 1 and falls back to 0 at t = 2.
const char* kTriangle = R"("u": {"type": "signal.Table", "params": {"points": [[0, 0], [1, 1], [2, 0]]}})";

TEST(LogicComparator, HysteresisOnTheWayUpAndDown) {
  const auto r = testing::RunLogic(std::string(kTriangle) + R"(,
      "c": {"type": "signal.Comparator", "params": {"on": 0.7, "off": 0.3}},
      "ci": {"type": "signal.Comparator", "params": {"threshold": 0.5, "hysteresis": 0.2, "invert": 1}})",
                                   R"(["u.y", "c.u", "ci.u"])", {"c.y", "ci.y"}, {{"c.y"}, {"ci.y", 1}}, 2.5);
  testing::ExpectHigh(r, "c.y", {{0.7, 1.7}});
  testing::ExpectHigh(r, "ci.y", {{-1.0, 0.6}, {1.6, kInf}});  // inverted, band [0.4, 0.6]; low at the start
  EXPECT_EQ(r.stats.events, 4);
}

TEST(LogicComparator, RejectsBadLevels) {
  using testing::ExpectRejected;
  core::GivenValues v;
  v.reals = {{"on", 0.2}, {"off", 0.3}};
  ExpectRejected<signal::Comparator>(v, "components.c.params.on: must not be below off");
  v.reals = {{"on", 0.4}, {"off", 0.3}, {"hysteresis", 0.1}};
  ExpectRejected<signal::Comparator>(v, "components.c.params.hysteresis: goes with threshold");
  v.reals = {{"on", 0.4}, {"off", 0.3}, {"threshold", 0.1}};
  ExpectRejected<signal::Comparator>(v, "components.c.params");
  v.reals = {{"on", 0.4}};
  ExpectRejected<signal::Comparator>(v, "components.c.params");
}

// A break shorter than T restarts the delay; the output drops at once with the input.
TEST(LogicOnDelay, OutputOnceTheInputHeldForT) {
  const auto r = testing::RunLogic(Hold("u", "[[0, 0], [0.2, 1], [0.3, 0], [0.5, 1], [1.0, 0], [1.1, 1]]") + R"(,
      "d": {"type": "signal.OnDelay", "params": {"T": "150 ms"}})",
                                   R"(["u.y", "d.u"])", {"d.y"}, {{"d.y"}}, 1.4);
  testing::ExpectHigh(r, "d.y", {{0.65, 1.0}, {1.25, kInf}});
}

// A continuous input: the delay runs from where it crosses the threshold.
TEST(LogicOnDelay, DelayFromAThresholdCrossing) {
  const auto r = testing::RunLogic(std::string(kTriangle) + R"(,
      "d": {"type": "signal.OnDelay", "params": {"T": 0.25, "threshold": 0.6}})",
                                   R"(["u.y", "d.u"])", {"d.y"}, {{"d.y"}}, 2.0);
  testing::ExpectHigh(r, "d.y", {{0.85, 1.4}});
}

// An input true from the start counts as true for ever, in both inits.
TEST(LogicOnDelay, InputTrueAtTheStart) {
  for (const char* init : {"steady", "given"}) {
    const auto r = testing::RunLogic(R"("u": {"type": "signal.Constant", "params": {"k": 1}},
        "d": {"type": "signal.OnDelay", "params": {"T": 0.2}})",
                                     R"(["u.y", "d.u"])", {"d.y"}, {{"d.y", 1}}, 0.5, init);
    testing::ExpectHigh(r, "d.y", {{-1.0, kInf}});
  }
}

TEST(LogicOnDelay, GuardsOfTheHeldStates) {
  core::GivenValues v;
  v.reals = {{"T", 0.2}};
  const auto d = testing::MakeComponent<signal::OnDelay>(v);
  const auto guard = [&](double state, double u, double t) {
    const double modes[2] = {state, 0.5};  // timing since t = 0.5
    std::vector<double> y = {u, 0.0}, yp(2, 0.0), f(2), g(2, std::nan(""));
    d.EvalResidual(t, false, modes, y.data(), yp.data(), f.data(), g.data());
    return g[0];
  };
  EXPECT_NEAR(guard(0, 0.2, 0.6), 0.3, 1e-15);   // idle: threshold - u
  EXPECT_NEAR(guard(1, 1.0, 0.6), 0.1, 1e-15);   // timing: min(u - threshold, t_start + T - t)
  EXPECT_NEAR(guard(1, 0.6, 0.6), 0.1, 1e-15);
  EXPECT_NEAR(guard(1, 0.55, 0.6), 0.05, 1e-15);
  EXPECT_NEAR(guard(2, 0.0, 0.6), -0.5, 1e-15);  // elapsed: u - threshold
}

// Non-retriggerable: the edge at 0.25 during the first pulse is ignored, and the input
// still true when it ends must fall (0.6) before the next edge (0.7) counts; the fall
// at 0.8 during the second pulse does not shorten it.
TEST(LogicPulse, PulsesOnRisingEdges) {
  const auto r = testing::RunLogic(
      Hold("u", "[[0, 0], [0.1, 1], [0.2, 0], [0.25, 1], [0.6, 0], [0.7, 1], [0.8, 0], [1.0, 1]]") + R"(,
      "p": {"type": "signal.Pulse", "params": {"T": "200 ms"}})",
      R"(["u.y", "p.u"])", {"p.y"}, {{"p.y"}}, 1.5);
  testing::ExpectHigh(r, "p.y", {{0.1, 0.3}, {0.7, 0.9}, {1.0, 1.2}});
}

TEST(LogicPulse, NoEdgeAtTheStart) {
  for (const char* init : {"steady", "given"}) {
    const auto r = testing::RunLogic(Hold("u", "[[0, 1], [0.3, 0], [0.4, 1]]") + R"(,
        "p": {"type": "signal.Pulse", "params": {"T": 0.05}})",
                                     R"(["u.y", "p.u"])", {"p.y"}, {{"p.y"}}, 0.6, init);
    testing::ExpectHigh(r, "p.y", {{0.4, 0.45}});
  }
}

// Set at 0.1, reset at 0.5; set at 0.9 while reset is true is overridden (reset
// dominant) and takes effect when reset falls at 1.0; the latch holds after set falls.
TEST(LogicSRLatch, ResetDominantAndStartState) {
  const std::string inputs = Hold("s", "[[0, 0], [0.1, 1], [0.2, 0], [0.9, 1], [1.1, 0]]") + ", " +
                             Hold("r", "[[0, 0], [0.5, 1], [0.6, 0], [0.8, 1], [1.0, 0]]");
  const auto run = testing::RunLogic(inputs + R"(,
      "q": {"type": "signal.SRLatch"}, "q1": {"type": "signal.SRLatch", "params": {"y0": 1}})",
                                     R"(["s.y", "q.set", "q1.set"], ["r.y", "q.reset", "q1.reset"])", {"q.y", "q1.y"},
                                     {{"q.y"}, {"q1.y", 1}}, 1.3);
  testing::ExpectHigh(run, "q.y", {{0.1, 0.5}, {1.0, kInf}});
  testing::ExpectHigh(run, "q1.y", {{-1.0, 0.5}, {1.0, kInf}});
}

// a on [0.1, 0.5), b on [0.3, 0.7), c on [0, 0.4).
TEST(LogicGates, AndOrNot) {
  const std::string inputs = Hold("a", "[[0, 0], [0.1, 1], [0.5, 0]]") + ", " +
                             Hold("b", "[[0, 0], [0.3, 1], [0.7, 0]]") + ", " + Hold("c", "[[0, 1], [0.4, 0]]");
  const auto r = testing::RunLogic(inputs + R"(,
      "and2": {"type": "signal.And"}, "and3": {"type": "signal.And"},
      "or2": {"type": "signal.Or"}, "or3": {"type": "signal.Or"}, "not": {"type": "signal.Not"})",
                                   R"(["a.y", "and2.u1", "and3.u1", "or2.u1", "or3.u1", "not.u"],
                                      ["b.y", "and2.u2", "and3.u2", "or2.u2", "or3.u2"], ["c.y", "and3.u3", "or3.u3"])",
                                   {"and2.y", "and3.y", "or2.y", "or3.y", "not.y"},
                                   {{"and2.y"}, {"and3.y"}, {"or2.y"}, {"or3.y", 1}, {"not.y", 1}}, 1.0);
  testing::ExpectHigh(r, "and2.y", {{0.3, 0.5}});
  testing::ExpectHigh(r, "and3.y", {{0.3, 0.4}});
  testing::ExpectHigh(r, "or2.y", {{0.1, 0.7}});
  testing::ExpectHigh(r, "or3.y", {{-1.0, 0.7}});
  testing::ExpectHigh(r, "not.y", {{-1.0, 0.1}, {0.5, kInf}});
}

// y = u1 = 3 while ctrl is true on [0.4, 0.8), else the ramp u2 = t.
TEST(LogicSwitch, SelectsByTheControlInput) {
  const auto r = testing::RunLogic(Hold("ctrl", "[[0, 0], [0.4, 1], [0.8, 0]]") + R"(,
      "u1": {"type": "signal.Constant", "params": {"k": 3}},
      "u2": {"type": "signal.Ramp", "params": {"duration": 1}},
      "sw": {"type": "signal.Switch"})",
                                   R"(["ctrl.y", "sw.ctrl"], ["u1.y", "sw.u1"], ["u2.y", "sw.u2"])", {"sw.y", "u2.y"},
                                   {}, 1.0);
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    const double t = r.tr.t[i];
    if (std::abs(t - 0.4) < 1e-6 || std::abs(t - 0.8) < 1e-6) continue;
    EXPECT_DOUBLE_EQ(r["sw.y"][i], t > 0.4 && t < 0.8 ? 3.0 : r["u2.y"][i]) << "t = " << t;
  }
}

// A ramp gated to zero by a boolean.
TEST(LogicProduct, GatesASignal) {
  const auto r = testing::RunLogic(Hold("gate", "[[0, 1], [0.5, 0]]") + R"(,
      "u": {"type": "signal.Ramp", "params": {"duration": 1, "height": 2}},
      "p": {"type": "signal.Product"})",
                                   R"(["u.y", "p.u1"], ["gate.y", "p.u2"])", {"p.y", "u.y"}, {}, 1.0);
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    const double t = r.tr.t[i];
    if (std::abs(t - 0.5) < 1e-6) continue;
    EXPECT_DOUBLE_EQ(r["p.y"][i], t < 0.5 ? r["u.y"][i] : 0.0) << "t = " << t;
  }
}

// A step up at 0.1 and down at 1.0: ramps at exactly +2/s and -4/s until y is within the
// band (rate tau, falling tau) of u, at 0.1 + (1 - 0.002)/2 and 1.0 + (1 - 0.004)/4, then
// exponential approaches with tau = 1 ms.
TEST(LogicRateLimiter, RampsAtTheLimitsAfterSteps) {
  const auto r = testing::RunLogic(Hold("u", "[[0, 0], [0.1, 1], [1.0, 0]]") + R"(,
      "rl": {"type": "signal.RateLimiter", "params": {"rate": 2, "falling": 4, "tau": "1 ms"}})",
                                   R"(["u.y", "rl.u"])", {"rl.y"}, {}, 1.5);
  const double up_end = 0.1 + 0.998 / 2.0, down_end = 1.0 + 0.996 / 4.0;
  const auto want = [&](double t) {
    if (t < 0.1) return 0.0;
    if (t < up_end) return 2.0 * (t - 0.1);
    if (t < 1.0) return 1.0 - 0.002 * std::exp(-(t - up_end) / 1e-3);
    if (t < down_end) return 1.0 - 4.0 * (t - 1.0);
    return 0.004 * std::exp(-(t - down_end) / 1e-3);
  };
  for (size_t i = 0; i < r.tr.t.size(); ++i) EXPECT_NEAR(r["rl.y"][i], want(r.tr.t[i]), 1e-7) << r.tr.t[i];
  EXPECT_EQ(r.stats.events, 4);  // into and out of each limit
}

// "init": "steady": every block takes its modes from its start inputs, as if they had been
// so for ever: a comparator by the middle of its band, a latch with both inputs true reset,
// a rate limiter at its input, a switch on its control input.
TEST(LogicStart, ModesFromTheStartInputs) {
  const auto r = testing::RunLogic(R"(
      "one": {"type": "signal.Constant", "params": {"k": 1}},
      "zero": {"type": "signal.Constant", "params": {"k": 0}},
      "u": {"type": "signal.Constant", "params": {"k": 0.55}},
      "above": {"type": "signal.Comparator", "params": {"on": 0.7, "off": 0.3}},
      "below": {"type": "signal.Comparator", "params": {"on": 0.9, "off": 0.3}},
      "set": {"type": "signal.SRLatch"}, "both": {"type": "signal.SRLatch", "params": {"y0": 1}},
      "rl": {"type": "signal.RateLimiter", "params": {"rate": 1}},
      "sw": {"type": "signal.Switch"}, "d": {"type": "signal.Derivative", "params": {"T": 0.01}})",
                                   R"(["one.y", "set.set", "both.set", "both.reset", "sw.ctrl", "sw.u1"],
                                      ["zero.y", "set.reset"], ["u.y", "above.u", "below.u", "rl.u", "sw.u2", "d.u"])",
                                   {"above.y", "below.y", "set.y", "both.y", "rl.y", "sw.y", "d.y"}, {}, 0.1);
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    EXPECT_EQ(r["above.y"][i], 1.0);  // 0.55 > (0.7 + 0.3)/2
    EXPECT_EQ(r["below.y"][i], 0.0);  // 0.55 < (0.9 + 0.3)/2
    EXPECT_EQ(r["set.y"][i], 1.0);
    EXPECT_EQ(r["both.y"][i], 0.0);  // reset dominant, whatever y0
    EXPECT_NEAR(r["rl.y"][i], 0.55, 1e-12);
    EXPECT_EQ(r["sw.y"][i], 1.0);
    EXPECT_NEAR(r["d.y"][i], 0.0, 1e-12);
  }
  EXPECT_EQ(r.stats.events, 0);
}

}  // namespace
}  // namespace hydromech
