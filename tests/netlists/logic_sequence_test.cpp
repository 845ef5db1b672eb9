// An emergency-stop sequence of a mine-hoist brake controller built only of logic and
// control blocks (no C++): the pulley speed trips an overspeed comparator, a first brake
// stage pulses for 200 ms, the trip held past the pulse latches the emergency stop until
// the operator resets it, a second stage follows 300 ms after the latch, the brake set
// point is switched and the drive torque gated to zero while latched, and the
// deceleration is the filtered derivative of the speed. The switching times, to
// round-off, from the time each boolean spends high (tests/logic_support.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "logic_support.hpp"

namespace hydromech {
namespace {

using testing::High;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Speed: 10 m/s^2 to 7 m/s at 0.7 s, then 7/1.3 m/s^2 down to rest at 2 s.
// trip: up through 6 m/s (0.6 s), down through 3 m/s (0.7 + 4 * 1.3/7 s).
const char* kComponents = R"(
  "speed": {"type": "signal.Table", "params": {"points": [[0, 0], [0.7, 7], [2.0, 0]]}},
  "trip": {"type": "signal.Comparator", "params": {"on": 6, "off": 3}},
  "stage1": {"type": "signal.Pulse", "params": {"T": "200 ms"}},
  "held": {"type": "signal.OnDelay", "params": {"T": "200 ms"}},
  "no_pulse": {"type": "signal.Not"},
  "set": {"type": "signal.And"},
  "reset": {"type": "signal.Step", "params": {"t_step": 1.8}},
  "estop": {"type": "signal.SRLatch"},
  "stage2": {"type": "signal.OnDelay", "params": {"T": "300 ms"}},
  "brake": {"type": "signal.Or"},
  "p_brake": {"type": "signal.Constant", "params": {"k": 80}},
  "p_normal": {"type": "signal.Constant", "params": {"k": 10}},
  "setpoint": {"type": "signal.Switch"},
  "running": {"type": "signal.Not"},
  "drive": {"type": "signal.Constant", "params": {"k": 5000}},
  "torque": {"type": "signal.Product"},
  "decel": {"type": "signal.Derivative", "params": {"T": "20 ms", "k": -1}})";

const char* kConnections = R"(
  ["speed.y", "trip.u", "decel.u"],
  ["trip.y", "stage1.u", "held.u"],
  ["stage1.y", "no_pulse.u", "brake.u1"],
  ["no_pulse.y", "set.u1"], ["held.y", "set.u2"],
  ["set.y", "estop.set"], ["reset.y", "estop.reset"],
  ["estop.y", "stage2.u", "setpoint.ctrl", "running.u"],
  ["stage2.y", "brake.u2"],
  ["p_brake.y", "setpoint.u1"], ["p_normal.y", "setpoint.u2"],
  ["drive.y", "torque.u1"], ["running.y", "torque.u2"])";

TEST(LogicSequence, EmergencyStopSwitchingTimes) {
  const std::vector<std::string> booleans = {"trip.y", "stage1.y", "held.y", "set.y", "estop.y", "stage2.y", "brake.y"};
  std::vector<std::string> outputs = booleans;
  std::vector<testing::Timed> timed;
  for (const std::string& b : booleans) timed.push_back({b});
  for (const char* o : {"setpoint.y", "torque.y", "decel.y"}) outputs.push_back(o);
  const auto r = testing::RunLogic(kComponents, kConnections, outputs, timed, 2.2);
  const double trip_off = 0.7 + 4.0 * 1.3 / 7.0;
  testing::ExpectHigh(r, "trip.y", {{0.6, trip_off}});
  testing::ExpectHigh(r, "stage1.y", {{0.6, 0.8}});
  testing::ExpectHigh(r, "held.y", {{0.8, trip_off}});
  testing::ExpectHigh(r, "set.y", {{0.8, trip_off}});  // no glitch at 0.6: held is still 0 there
  testing::ExpectHigh(r, "estop.y", {{0.8, 1.8}});     // latched past the trip, until the reset
  testing::ExpectHigh(r, "stage2.y", {{1.1, 1.8}});
  testing::ExpectHigh(r, "brake.y", {{0.6, 0.8}, {1.1, 1.8}});
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    const double t = r.tr.t[i];
    if (std::abs(t - 0.8) < 1e-6 || std::abs(t - 1.8) < 1e-6) continue;
    const bool latched = t > 0.8 && t < 1.8;
    EXPECT_EQ(r["setpoint.y"][i], latched ? 80.0 : 10.0) << "t = " << t;
    EXPECT_EQ(r["torque.y"][i], latched ? 0.0 : 5000.0) << "t = " << t;
  }
  // Steady start: the filter at rest (y = 0), then -10 (1 - exp(-t/T)); decelerating at 7/1.3.
  EXPECT_EQ(r["decel.y"].front(), 0.0);
  EXPECT_NEAR(r["decel.y"][20], -10.0 * (1.0 - std::exp(-0.1 / 0.02)), 1e-4);  // t = 0.1
  EXPECT_NEAR(r["decel.y"][200], 7.0 / 1.3, 1e-4);                               // t = 1.0
  EXPECT_EQ(r.tr.t[200], 1.0);
}

// The start from the steady state (the default init) and from the start values: the
// modes follow the start state, the outputs are those of a controller at rest.
TEST(LogicSequence, StartsAtRest) {
  for (const char* init : {"steady", "given"}) {
    const auto r = testing::RunLogic(kComponents, kConnections,
                                     {"trip.y", "stage1.y", "held.y", "set.y", "estop.y", "stage2.y", "brake.y",
                                      "setpoint.y", "torque.y", "no_pulse.y", "running.y"},
                                     {}, 0.1, init);
    for (const char* off : {"trip.y", "stage1.y", "held.y", "set.y", "estop.y", "stage2.y", "brake.y"}) {
      EXPECT_EQ(r[off].front(), 0.0) << off << ", init " << init;
    }
    EXPECT_EQ(r["no_pulse.y"].front(), 1.0) << init;
    EXPECT_EQ(r["running.y"].front(), 1.0) << init;
    EXPECT_EQ(r["setpoint.y"].front(), 10.0) << init;
    EXPECT_EQ(r["torque.y"].front(), 5000.0) << init;
    EXPECT_EQ(r.stats.events, 0) << init;
  }
}

// The settle after an event is zero-delay, one block per round (docs/events.md, "Logic
// blocks"): with the trip itself instead of the OnDelay into the And, the trip reaches
// the And a round before the Not of the pulse it starts, the And is true for that one
// round at 0.6 s and the latch keeps it. This documents the semantics; the sequence
// above is composed so that the inputs of the And change in the same round.
TEST(LogicSequence, PathsOfUnequalDepthGlitchForOneRound) {
  const auto r = testing::RunLogic(R"(
      "speed": {"type": "signal.Ramp", "params": {"height": 10, "duration": 1}},
      "trip": {"type": "signal.Comparator", "params": {"on": 6, "off": 3}},
      "stage1": {"type": "signal.Pulse", "params": {"T": "200 ms"}},
      "no_pulse": {"type": "signal.Not"},
      "set": {"type": "signal.And"},
      "zero": {"type": "signal.Constant", "params": {"k": 0}},
      "estop": {"type": "signal.SRLatch"})",
                                   R"(["speed.y", "trip.u"], ["trip.y", "stage1.u", "set.u1"],
      ["stage1.y", "no_pulse.u"], ["no_pulse.y", "set.u2"], ["set.y", "estop.set"], ["zero.y", "estop.reset"])",
                                   {"set.y", "estop.y"}, {{"set.y"}, {"estop.y"}}, 1.0);
  testing::ExpectHigh(r, "set.y", {{0.8, kInf}});
  testing::ExpectHigh(r, "estop.y", {{0.6, kInf}});  // latched by the glitch, not at 0.8
}

// A chain of n Not blocks behind a step switches at the step, one block per settle round:
// 11 in a row (the first one flipped by the step itself) are what the 12 rounds of the
// settle allow; a 12th stops the run with "no consistent mode" (docs/events.md).
std::string NotChain(int n) {
  std::string components = R"("u": {"type": "signal.Step", "params": {"t_step": 0.1}})";
  std::string connections;
  std::string from = "u.y";
  for (int i = 0; i < n; ++i) {
    const std::string name = "n" + std::to_string(i);
    components += R"(, ")" + name + R"(": {"type": "signal.Not"})";
    connections += std::string(i > 0 ? ", " : "") + R"([")" + from + R"(", ")" + name + R"(.u"])";
    from = name + ".y";
  }
  return R"({"components": {)" + components + R"(}, "connections": [)" + connections +
         R"(], "simulation": {"t_end": 0.2, "output_interval": 0.05}, "outputs": [")" + from + R"("]})";
}

TEST(LogicSequence, ChainsSwitchAtOneInstantUpToElevenBlocks) {
  const auto net = testing::Load(NotChain(11));
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  EXPECT_EQ(tr[0].front(), 1.0);  // 11 inversions of 0
  EXPECT_EQ(tr[0].back(), 0.0);   // and of 1
  const auto longer = testing::Load(NotChain(12));
  try {
    testing::Simulate(longer, testing::OptionsOf(longer));
    ADD_FAILURE() << "a chain of 12 settled";
  } catch (const core::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("no consistent mode"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydromech
