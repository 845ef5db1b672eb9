// Signal sources (Sine, Square, Triangle, Ramp) and blocks (Gain, Sum, Saturation):
// values at their corners with the solver's left limits, breakpoints, and netlists.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "components/signal/ramp.hpp"
#include "components/signal/sine.hpp"
#include "components/signal/square.hpp"
#include "components/signal/table.hpp"
#include "components/signal/triangle.hpp"
#include "core/errors.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

template <typename C>
C Make(const std::map<std::string, double>& reals) {
  core::GivenValues v;
  v.reals = reals;
  return C(core::BuildParameters(C::kDeclaration, "s", "components.s", v));
}

template <typename C>
std::vector<double> BreakpointsOf(const C& c, double t0, double t1) {
  std::vector<double> out;
  c.Breakpoints(t0, t1, out);
  std::erase_if(out, [&](double t) { return t < t0 || t > t1; });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

signal::Table MakeTable(const core::Table& points, const std::string& interpolation) {
  core::GivenValues v;
  v.tables["points"] = points;
  v.texts["interpolation"] = interpolation;
  return signal::Table(core::BuildParameters(signal::Table::kDeclaration, "u", "components.u", v));
}

TEST(SignalTable, HoldTakesTheLeftLimitAtEachPoint) {
  const auto u = MakeTable({{0.0, 1.0}, {0.5, 3.0}, {2.0, -1.0}}, "hold");
  EXPECT_EQ(u.Value(-1.0, false), 1.0);  // constant before the first point
  EXPECT_EQ(u.Value(0.25, false), 1.0);
  EXPECT_EQ(u.Value(0.5, true), 1.0);  // the left limit at a step: the value before it
  EXPECT_EQ(u.Value(0.5, false), 3.0);
  EXPECT_EQ(u.Value(1.999, false), 3.0);
  EXPECT_EQ(u.Value(2.0, true), 3.0);
  EXPECT_EQ(u.Value(2.0, false), -1.0);
  EXPECT_EQ(u.Value(50.0, false), -1.0);  // and after the last
  EXPECT_EQ(BreakpointsOf(u, 0.0, 10.0), (std::vector<double>{0.0, 0.5, 2.0}));
}

TEST(SignalTable, LinearInterpolatesAndIsContinuous) {
  const auto u = MakeTable({{0.0, 1.0}, {0.5, 3.0}, {2.0, -1.0}}, "linear");
  EXPECT_EQ(u.Value(-1.0, false), 1.0);
  EXPECT_DOUBLE_EQ(u.Value(0.25, false), 2.0);
  EXPECT_DOUBLE_EQ(u.Value(0.5, true), 3.0);
  EXPECT_DOUBLE_EQ(u.Value(0.5, false), 3.0);
  EXPECT_DOUBLE_EQ(u.Value(1.25, false), 1.0);
  EXPECT_DOUBLE_EQ(u.Value(2.0, true), -1.0);
  EXPECT_EQ(u.Value(3.0, false), -1.0);
  // The kinks are breakpoints too: the solver does not integrate across a slope change.
  EXPECT_EQ(BreakpointsOf(u, 0.1, 10.0), (std::vector<double>{0.5, 2.0}));
  const auto single = MakeTable({{1.0, 7.0}}, "linear");
  EXPECT_EQ(single.Value(0.0, false), 7.0);
  EXPECT_EQ(single.Value(5.0, false), 7.0);
}

TEST(SignalTable, BadTablesNameTheParameter) {
  const std::vector<std::pair<core::Table, std::string>> bad = {
      {{}, "needs at least one point"},
      {{{0.0, 1.0}, {0.0, 2.0}}, "times must increase (row 1)"},
      {{{0.0, 1.0}, {1.0}}, "row 1 must be [t, y]"},
  };
  for (const auto& [points, message] : bad) {
    try {
      MakeTable(points, "hold");
      ADD_FAILURE() << "accepted: " << message;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("components.u.params.points"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  try {
    MakeTable({{0.0, 1.0}}, "spline");
    ADD_FAILURE() << "accepted interpolation \"spline\"";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(R"(components.u.params.interpolation: expected one of "hold", "linear")"),
              std::string::npos)
        << e.what();
  }
}

TEST(SignalSine, ValuesAndStart) {
  const auto s = Make<signal::Sine>({{"amplitude", 2.0}, {"frequency", 5.0}, {"phase", 0.5}, {"offset", 1.0},
                                     {"t_start", 0.2}});
  EXPECT_EQ(s.Value(0.1, false), 1.0);
  EXPECT_EQ(s.Value(0.2, true), 1.0);  // left limit at the start: before the jump
  EXPECT_DOUBLE_EQ(s.Value(0.2, false), 1.0 + 2.0 * std::sin(0.5));
  for (double t : {0.25, 0.33, 1.7}) {
    EXPECT_NEAR(s.Value(t, false), 1.0 + 2.0 * std::sin(2.0 * std::numbers::pi * 5.0 * (t - 0.2) + 0.5), 1e-14);
  }
  EXPECT_EQ(BreakpointsOf(s, 0.0, 1.0), std::vector<double>{0.2});
}

// Corners: at a jump the left limit is the old level, the right value the new one.
TEST(SignalSquare, ValuesAtCornersAndBreakpoints) {
  const auto q = Make<signal::Square>({{"amplitude", 2.0}, {"frequency", 1.0}, {"duty", 0.3}, {"offset", 0.5},
                                       {"t_start", 0.5}});
  EXPECT_EQ(q.Value(0.0, false), 0.5);
  EXPECT_EQ(q.Value(0.5, true), 0.5);   // before the first rising edge
  EXPECT_EQ(q.Value(0.5, false), 2.5);  // high
  EXPECT_EQ(q.Value(0.8, true), 2.5);
  EXPECT_EQ(q.Value(0.8, false), -1.5);  // low after duty * T
  EXPECT_EQ(q.Value(1.2, false), -1.5);
  EXPECT_EQ(q.Value(1.5, true), -1.5);
  EXPECT_EQ(q.Value(1.5, false), 2.5);
  EXPECT_EQ(q.Value(1.8, true), 2.5);
  EXPECT_EQ(q.Value(1.8, false), -1.5);
  const std::vector<double> bp = BreakpointsOf(q, 0.0, 2.0);
  ASSERT_EQ(bp.size(), 4u);
  EXPECT_DOUBLE_EQ(bp[0], 0.5);
  EXPECT_DOUBLE_EQ(bp[1], 0.8);
  EXPECT_DOUBLE_EQ(bp[2], 1.5);
  EXPECT_DOUBLE_EQ(bp[3], 1.8);
  // Every breakpoint is a jump, decided by the same corner times (no rounding gap).
  for (double tb : BreakpointsOf(q, 0.0, 100.0)) EXPECT_NE(q.Value(tb, true), q.Value(tb, false)) << tb;
  // Duty 0.5: the sign of the sine of the same frequency and start.
  const auto sq = Make<signal::Square>({{"frequency", 3.0}, {"t_start", 0.1}});
  const auto sn = Make<signal::Sine>({{"frequency", 3.0}, {"t_start", 0.1}});
  for (double t = 0.11; t < 2.0; t += 0.0173) {
    EXPECT_EQ(sq.Value(t, false), sn.Value(t, false) > 0.0 ? 1.0 : -1.0) << t;
  }
}

TEST(SignalTriangle, ValuesAtCornersAndBreakpoints) {
  const auto tr = Make<signal::Triangle>({{"amplitude", 2.0}, {"frequency", 0.5}, {"offset", 1.0}, {"t_start", 1.0}});
  // T = 2 s: corners 1.0 (start), 1.5 (peak), 2.5 (trough), 3.5 (peak), ...
  EXPECT_EQ(tr.Value(0.5, false), 1.0);
  EXPECT_EQ(tr.Value(1.0, false), 1.0);
  EXPECT_DOUBLE_EQ(tr.Value(1.5, false), 3.0);
  EXPECT_DOUBLE_EQ(tr.Value(1.5, true), 3.0);  // continuous: left and right agree
  EXPECT_DOUBLE_EQ(tr.Value(2.5, false), -1.0);
  EXPECT_DOUBLE_EQ(tr.Value(3.5, false), 3.0);
  EXPECT_DOUBLE_EQ(tr.Value(2.0, false), 1.0);   // zero crossings with the sine
  EXPECT_DOUBLE_EQ(tr.Value(3.0, false), 1.0);
  EXPECT_DOUBLE_EQ(tr.Value(1.25, false), 2.0);  // slope 4 A / T = 4 1/s
  EXPECT_DOUBLE_EQ(tr.Value(2.75, false), 0.0);
  const std::vector<double> bp = BreakpointsOf(tr, 0.0, 4.0);
  ASSERT_EQ(bp.size(), 4u);
  EXPECT_DOUBLE_EQ(bp[0], 1.0);
  EXPECT_DOUBLE_EQ(bp[1], 1.5);
  EXPECT_DOUBLE_EQ(bp[2], 2.5);
  EXPECT_DOUBLE_EQ(bp[3], 3.5);
  // Between corners it is linear and bounded by the amplitude.
  for (double t = 1.01; t < 40.0; t += 0.0371) {
    EXPECT_LE(std::abs(tr.Value(t, false) - 1.0), 2.0 + 1e-12);
    const double h = 1e-6;
    const double slope = (tr.Value(t + h, false) - tr.Value(t - h, false)) / (2 * h);
    EXPECT_NEAR(std::abs(slope), 4.0, 1e-5) << t;
  }
}

TEST(SignalRamp, ValuesAndBreakpoints) {
  const auto r = Make<signal::Ramp>({{"height", 3.0}, {"duration", 2.0}, {"offset", -1.0}, {"t_start", 0.5}});
  EXPECT_EQ(r.Value(0.0), -1.0);
  EXPECT_EQ(r.Value(0.5), -1.0);
  EXPECT_DOUBLE_EQ(r.Value(1.5), 0.5);
  EXPECT_EQ(r.Value(2.5), 2.0);
  EXPECT_EQ(r.Value(9.0), 2.0);
  EXPECT_EQ(BreakpointsOf(r, 0.0, 5.0), (std::vector<double>{0.5, 2.5}));
}

/// The InputError of building C from `reals`, or "no error".
template <typename C>
std::string ErrorOf(const std::map<std::string, double>& reals) {
  try {
    Make<C>(reals);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

// The declared bounds of the sources: the message names the JSON path of the parameter.
TEST(SignalSources, OutOfRangeParametersNameThePath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {ErrorOf<signal::Ramp>({{"duration", 0.0}}), "components.s.params.duration: must be positive"},
      {ErrorOf<signal::Square>({{"frequency", 0.0}}), "components.s.params.frequency: must be positive"},
      {ErrorOf<signal::Triangle>({{"frequency", -1.0}}), "components.s.params.frequency: must be positive"},
      {ErrorOf<signal::Sine>({{"frequency", -1.0}}), "components.s.params.frequency: must not be negative"},
      {ErrorOf<signal::Square>({{"frequency", 1.0}, {"duty", 0.0}}), "components.s.params.duty: must lie in (0, 1)"},
      {ErrorOf<signal::Square>({{"frequency", 1.0}, {"duty", 1.0}}), "components.s.params.duty: must lie in (0, 1)"},
  };
  for (const auto& [what, want] : cases) EXPECT_NE(what.find(want), std::string::npos) << what;
  // A sine of frequency 0 is the constant offset + amplitude sin(phase).
  EXPECT_EQ(Make<signal::Sine>({{"frequency", 0.0}, {"phase", 0.5}}).Value(1.0, false), std::sin(0.5));
}

// A square wave through a gain, simulated: at every output time the exact value, and at a
// corner the value from the left (the solver stops there and re-initialises).
TEST(SignalSquare, SimulatedWithBreakpoints) {
  const auto net = testing::Load(R"({
    "components": {
      "sq": {"type": "signal.Square", "params": {"amplitude": 2, "frequency": "2 Hz", "duty": 0.25, "t_start": 0.1}},
      "g": {"type": "signal.Gain", "params": {"k": -3}}},
    "connections": [["sq.y", "g.u"]],
    "simulation": {"t_end": 1.0, "output_interval": 0.025},
    "outputs": ["sq.y", "g.y"]})");
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, testing::OptionsOf(net), &stats);
  const auto& sq = dynamic_cast<const signal::Square&>(net.network->component(net.network->FindInstance("sq")));
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_EQ(tr[0][i], sq.Value(tr.t[i], true)) << "t = " << tr.t[i];
    EXPECT_EQ(tr[1][i], -3.0 * tr[0][i]);
  }
  EXPECT_EQ(stats.reinitialisations, 4);  // corners 0.1, 0.225, 0.6, 0.725 (1.1 is past the end)
}

std::string SumNetlist(const std::string& signs, int inputs) {
  std::string comps = R"("sum": {"type": "signal.Sum", "params": {"signs": ")" + signs + R"("}})";
  std::string conns;
  for (int i = 1; i <= inputs; ++i) {
    comps += R"(, "c)" + std::to_string(i) + R"(": {"type": "signal.Constant", "params": {"k": )" +
             std::to_string(i * i) + "}}";
    conns += std::string(i > 1 ? ", " : "") + R"(["c)" + std::to_string(i) + R"(.y", "sum.u)" + std::to_string(i) + R"("])";
  }
  return R"({"components": {)" + comps + R"(}, "connections": [)" + conns +
         R"(], "simulation": {"t_end": 0.1, "output_interval": 0.1}, "outputs": ["sum.y"]})";
}

TEST(SignalSum, SignsAndInputs) {
  for (const auto& [signs, want] : std::vector<std::pair<std::string, double>>{
           {"++", 1 + 4}, {"+-", 1 - 4}, {"-+-", -1 + 4 - 9}, {"++++++++", 204}, {"+-+-+-+-", -36}}) {
    const auto net = testing::Load(SumNetlist(signs, static_cast<int>(signs.size())));
    const auto tr = testing::Simulate(net, testing::OptionsOf(net));
    EXPECT_EQ(tr[0].back(), want) << signs;
  }
  const auto error = [](const std::string& json) {
    try {
      testing::Load(json);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(SumNetlist("++-", 2)).find("components.sum.params.signs: has 3 signs but u3 must be connected"),
            std::string::npos)
      << error(SumNetlist("++-", 2));
  EXPECT_NE(error(SumNetlist("+-", 3)).find("has 2 signs, so u3 must stay unconnected"), std::string::npos);
  EXPECT_NE(error(SumNetlist("+*", 2)).find("expected only '+' and '-'"), std::string::npos);
  EXPECT_NE(error(SumNetlist("+", 2)).find("needs 2 to 8 signs"), std::string::npos);
}

// Saturation: a ramp from -3 to 3 clipped to [-1, 2].
TEST(SignalSaturation, Limits) {
  const auto net = testing::Load(R"({
    "components": {
      "r": {"type": "signal.Ramp", "params": {"offset": -3, "height": 6, "duration": 1.0}},
      "sat": {"type": "signal.Saturation", "params": {"lower": -1, "upper": 2}}},
    "connections": [["r.y", "sat.u"]],
    "simulation": {"t_end": 1.0, "output_interval": 0.01},
    "outputs": ["r.y", "sat.y"]})");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  for (size_t i = 0; i < tr.t.size(); ++i) {
    EXPECT_DOUBLE_EQ(tr[1][i], std::min(2.0, std::max(-1.0, tr[0][i]))) << "t = " << tr.t[i];
  }
  EXPECT_EQ(tr[1].front(), -1.0);
  EXPECT_EQ(tr[1].back(), 2.0);
  EXPECT_THROW(testing::Load(R"({"components": {"c": {"type": "signal.Constant", "params": {"k": 0}},
      "sat": {"type": "signal.Saturation", "params": {"lower": 1, "upper": 1}}}, "connections": [["c.y", "sat.u"]]})"),
               core::InputError);
}

}  // namespace
}  // namespace hydromech
