// Subcircuits: flattening, exposed ports, parameter scopes and multiplicity.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "netlists/expression.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

// Two identical branches (restriction + volume) fed from one source: as two
// subcircuit instances, as one instance with count 2, and flat.
const char* kSub = R"(
  "subcircuits": {"lib.Branch": {
    "ports": {"in": "r.a", "out": "vol.a"},
    "parameters": {"G": 1e-11, "V": "1 L"},
    "components": {"r": {"type": "hydraulic.LaminarRestriction", "params": {"G": "G"}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "V", "p0": 0}}},
    "connections": [["r.b", "vol.a"]]}},
)";
const char* kTail = R"(
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "simulation": {"t_end": 0.2, "rtol": 1e-8, "atol": 1e-8, "output_interval": 0.02, "init": "given"})";

TEST(Subcircuit, CountEqualsSeparateInstancesAndFlatNetlist) {
  const auto two = testing::Load(std::string("{") + kSub + R"(
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "b1": {"type": "lib.Branch", "params": {"G": "2e-11"}},
                   "b2": {"type": "lib.Branch", "params": {"G": "2e-11"}}},
    "connections": [["src.a", "b1.in", "b2.in"]],
    "outputs": ["b1.out.p", "src.a.q", "b2.vol.a.p"],)" + kTail + "}");
  const auto counted = testing::Load(std::string("{") + kSub + R"(
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "b": {"type": "lib.Branch", "count": 2, "params": {"G": "2e-11"}}},
    "connections": [["src.a", "b.in"]],
    "outputs": ["b.out.p", "src.a.q", "b.vol.a.p"],)" + kTail + "}");
  const auto flat = testing::Load(std::string("{") + R"(
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 4e-11}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "2 L", "p0": 0}}},
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
    "outputs": ["vol.a.p", "src.a.q", "vol.a.p"],)" + kTail + "}");
  EXPECT_EQ(two.network->size(), 4);
  EXPECT_EQ(counted.network->size(), 3);
  const auto a = testing::Simulate(two, testing::OptionsOf(two));
  const auto b = testing::Simulate(counted, testing::OptionsOf(counted));
  const auto c = testing::Simulate(flat, testing::OptionsOf(flat));
  ASSERT_EQ(a.t.size(), c.t.size());
  for (size_t i = 0; i < a.t.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(a[k][i], c[k][i], 1e-7 * std::abs(c[k][i]) + 1e-12) << "column " << k << " t " << a.t[i];
      EXPECT_NEAR(b[k][i], c[k][i], 1e-7 * std::abs(c[k][i]) + 1e-12) << "column " << k << " t " << a.t[i];
    }
  }
  EXPECT_GT(c[0].back(), 5e5);  // it did charge
}

// An exposed port that is also connected inside its subcircuit (the return line "T" of a
// power unit and of each brake channel) joins one node when the instances are joined
// outside, however many: the chain src -> b1 -> (b1.out = b2.out) must be one node.
TEST(Subcircuit, ExposedPortsConnectedInsideAndOutsideMerge) {
  const char* sub = R"(
  "subcircuits": {"lib.Tee": {
    "ports": {"in": "r.a", "out": "r.b"},
    "parameters": {"G": 1e-11},
    "components": {"r": {"type": "hydraulic.LaminarRestriction", "params": {"G": "G"}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
    "connections": [["r.b", "vol.a"]]}},
  )";
  const auto net = testing::Load(std::string("{") + sub + R"(
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "b1": {"type": "lib.Tee"}, "b2": {"type": "lib.Tee"}, "b3": {"type": "lib.Tee"}},
    "connections": [["src.a", "b1.in", "b2.in", "b3.in"], ["b1.out", "b2.out", "b3.out"]],
    "outputs": ["b1.vol.a.p", "b3.vol.a.p"],)" + kTail + "}");
  EXPECT_EQ(net.network->size(), 3);  // the source node, the joined outlet node, the source's flow
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  for (size_t i = 0; i < tr.t.size(); ++i) EXPECT_DOUBLE_EQ(tr[0][i], tr[1][i]);
}

// A subcircuit parameter whose default is a word is a text parameter: its components'
// text parameters may name it, an instance may set it (literally or by a netlist text
// parameter), and a number for it is rejected.
TEST(Subcircuit, TextParametersPassThrough) {
  const std::string sub = R"(
  "subcircuits": {"lib.Ramp": {
    "ports": {"y": "tab.y"},
    "parameters": {"mode": "hold", "y1": 1},
    "components": {"tab": {"type": "signal.Table", "params": {"interpolation": "mode", "points": [[0, 0], [1, "y1"]]}}},
    "connections": []}},
  )";
  const auto text = [&](const std::string& instances) {
    return std::string("{") + sub + R"("parameters": {"interp": "linear"}, "components": {)" + instances +
           R"(, "g": {"type": "signal.Gain", "params": {"k": 1}}}, "connections": [["a.y", "g.u"]],
           "simulation": {"t_end": 1, "output_interval": 0.5}, "outputs": ["a.y"]})";
  };
  const auto held = testing::Load(text(R"("a": {"type": "lib.Ramp"})"));
  EXPECT_DOUBLE_EQ(testing::Simulate(held, testing::OptionsOf(held))[0][1], 0.0);  // hold: 0 until t = 1
  const auto linear = testing::Load(text(R"("a": {"type": "lib.Ramp", "params": {"mode": "interp"}})"));
  EXPECT_DOUBLE_EQ(testing::Simulate(linear, testing::OptionsOf(linear))[0][1], 0.5);
  const auto literal = testing::Load(text(R"("a": {"type": "lib.Ramp", "params": {"mode": "linear"}})"));
  EXPECT_DOUBLE_EQ(testing::Simulate(literal, testing::OptionsOf(literal))[0][1], 0.5);
  try {
    testing::Load(text(R"("a": {"type": "lib.Ramp", "params": {"mode": 3}})"));
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.a.params.mode: expected a text (the default is one)"),
              std::string::npos) << e.what();
  }
  try {
    testing::Load(text(R"("a": {"type": "lib.Ramp", "params": {"mode": "cubic"}})"));
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("interpolation"), std::string::npos) << e.what();
  }
}

TEST(Subcircuit, UnknownSubcircuitParameterIsNamed) {
  try {
    testing::Load(std::string("{") + kSub + R"(
      "components": {"src": {"type": "hydraulic.PressureSource"}, "b": {"type": "lib.Branch", "params": {"GG": 1}}},
      "connections": [["src.a", "b.in"]],)" + kTail + "}");
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.b.params.GG: subcircuit lib.Branch has no parameter 'GG'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Expressions, ParametersWithDimensions) {
  const auto net = testing::Load(R"({
    "parameters": {"N": 4, "A": "74.6 cm^2", "V0": "4.44 L", "L": "2 mm", "Vtot": "V0 + 2*N*A*L"},
    "components": {"t": {"type": "hydraulic.Tank"}, "vol": {"type": "hydraulic.Volume", "params": {"V": "V0*2"}}},
    "connections": [["t.a", "vol.a"]], "simulation": {"t_end": 1, "output_interval": 1}})");
  EXPECT_EQ(net.network->size(), 2);
  try {
    testing::Load(R"({"parameters": {"A": "1 m^2", "p": "1 bar", "x": "A + p"},
      "components": {"t": {"type": "hydraulic.Tank"}}})");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.x:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("adds area [m^2] and pressure [Pa]"), std::string::npos) << e.what();
  }
}

// A number in an expression may carry one unit symbol; a name after a number is a unit.
TEST(Expressions, NumbersWithUnits) {
  const auto eval = [](const std::string& text) {
    return netlists::EvaluateExpression(text, [](const std::string& n) -> std::optional<core::Quantity> {
      if (n == "t_estop") return core::ParseQuantity("5 s");
      if (n == "N") return core::ParseQuantity("4");
      return std::nullopt;
    });
  };
  EXPECT_DOUBLE_EQ(eval("t_estop + 0.2 s").si, 5.2);
  EXPECT_DOUBLE_EQ(eval("t_estop - 200ms").si, 4.8);
  EXPECT_DOUBLE_EQ(eval("2*N").si, 8.0);                    // a parameter after '*'
  EXPECT_DOUBLE_EQ(eval("2 N").si, 2.0);                    // two newtons
  EXPECT_TRUE(eval("2 N").dim == core::ParseUnit("N").dim);
  EXPECT_DOUBLE_EQ(eval("3 mm^2 * 2").si, 6e-6);            // the exponent belongs to the unit
  EXPECT_DOUBLE_EQ(eval("(20 bar - 5 bar)/1 bar").si, 15.0);
  EXPECT_THROW(eval("t_estop + 0.2 s + 1 bar"), core::InputError);  // adds time and pressure
  try {
    eval("1 furlong");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown unit 'furlong'"), std::string::npos) << e.what();
  }
}

// min, max, ceil, floor, round: a segment count that follows a length, "max(4, ceil(L/(2 m)))".
TEST(Expressions, Functions) {
  const auto eval = [](const std::string& text) {
    return netlists::EvaluateExpression(text, [](const std::string& n) -> std::optional<core::Quantity> {
      if (n == "L") return core::ParseQuantity("5 m");
      if (n == "p") return core::ParseQuantity("20 bar");
      if (n == "max") return core::ParseQuantity("3");  // a parameter may still be named like a function
      return std::nullopt;
    });
  };
  const auto error = [&](const std::string& text) {
    try {
      eval(text);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_DOUBLE_EQ(eval("max(4, ceil(L/(2 m)))").si, 4.0);
  EXPECT_DOUBLE_EQ(eval("max(4, ceil(10*L/(2 m)))").si, 25.0);
  EXPECT_DOUBLE_EQ(eval("floor(2.7) + round(2.5) + ceil(-0.5)").si, 5.0);
  EXPECT_DOUBLE_EQ(eval("min(p, 15 bar, 30 bar)").si, 15e5);
  EXPECT_TRUE(eval("max(0, p)").dim == core::ParseUnit("Pa").dim);  // a bare number fits any dimension
  EXPECT_DOUBLE_EQ(eval("2 * max").si, 6.0);
  EXPECT_NE(error("max(p, L)").find("max of pressure"), std::string::npos) << error("max(p, L)");
  EXPECT_NE(error("ceil(L)").find("ceil of length [m]: divide by a unit first"), std::string::npos) << error("ceil(L)");
  EXPECT_NE(error("min(3)").find("min takes two or more values"), std::string::npos);
  EXPECT_NE(error("round(1, 2)").find("round takes one value"), std::string::npos);
  EXPECT_NE(error("sqrt(4)").find("no function named 'sqrt'"), std::string::npos);
  EXPECT_NE(error("max(1, 2").find("missing ')'"), std::string::npos);
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// "der(NAME)" is the netlists' output syntax: core resolves plain probe names only.
TEST(Outputs, DerivativeSyntaxBelongsToTheNetlist) {
  const auto net = netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json",
                                             {}, DefaultRegistry());
  const core::Network& n = *net.network;
  const auto p = netlists::FindOutputProbe(n, "der(V0.a.p)");
  EXPECT_EQ(p.kind, core::Network::Probe::kDerivative);
  EXPECT_EQ(p.index, n.FindProbe("V0.a.p").index);
  EXPECT_EQ(netlists::FindOutputProbe(n, "V0.a.p").kind, core::Network::Probe::kVariable);
  EXPECT_THROW(n.FindProbe("der(V0.a.p)"), core::InputError);
  EXPECT_THROW(netlists::FindOutputProbe(n, "der()"), core::InputError);
}

}  // namespace
}  // namespace hydromech
