// "extends": a scenario netlist derived from a library netlist.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

const char* kBase = R"({
  "parameters": {"P": "10 bar", "G": 1e-11},
  "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
                 "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": "G"}},
                 "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
  "simulation": {"t_end": 0.1, "output_interval": 0.05, "init": "given"},
  "outputs": ["vol.a.p"]})";

TEST(Extends, OverridesMergesDeletesAndJoinsNodes) {
  testing::TempDir dir;
  dir.Write("base.json", kBase);
  // A second restriction in parallel, joined to the existing nodes; r's conductance merged.
  const std::string derived = dir.Write("derived.json", R"({
    "extends": "base.json",
    "parameters": {"P": "20 bar"},
    "components": {"r": {"params": {"G": 2e-11}},
                   "r2": {"type": "hydraulic.LaminarRestriction", "params": {"G": 3e-11}}},
    "connections": [["src.a", "r2.a"], ["r2.b", "vol.a"]],
    "simulation": {"t_end": 0.2},
    "outputs": ["vol.a.p", "src.a.q"]})");
  const auto net = netlists::LoadNetlistFile(derived, {}, DefaultRegistry());
  EXPECT_EQ(net.simulation.t_end, 0.2);
  EXPECT_EQ(net.simulation.output_interval, 0.05);
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // At t = 0 the volume is empty: the flow is (G_r + G_r2) * P = 5e-11 * 20e5.
  EXPECT_NEAR(tr[1][0], -5e-11 * 20e5, 1e-12);  // into the source's port: minus what it delivers

  // Deleting the source removes it from its node; a new source takes its place.
  const std::string swap = dir.Write("swap.json", R"({
    "extends": "base.json",
    "components": {"src": null, "tank": {"type": "hydraulic.Tank", "params": {"p": "5 bar"}}},
    "connections": [["tank.a", "r.a"]]})");
  const auto net2 = netlists::LoadNetlistFile(swap, {}, DefaultRegistry());
  const auto tr2 = testing::Simulate(net2, testing::OptionsOf(net2));
  EXPECT_GT(tr2[0].back(), 1e5);
  EXPECT_LT(tr2[0].back(), 5e5);
}

TEST(Extends, DeletingAnUnknownComponentIsAnError) {
  testing::TempDir dir;
  dir.Write("base.json", kBase);
  const std::string bad = dir.Write("bad.json", R"({"extends": "base.json", "components": {"valve": null}})");
  try {
    netlists::LoadNetlistFile(bad, {}, DefaultRegistry());
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.valve: null deletes a component of the base"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hydromech

namespace hydromech {
namespace {

// "disconnect" takes a port out of the base's node, so an element can go in between.
TEST(Extends, DisconnectInsertsAnElementBetweenTwoPorts) {
  testing::TempDir dir;
  dir.Write("base.json", kBase);
  const std::string derived = dir.Write("insert.json", R"({
    "extends": "base.json",
    "disconnect": ["vol.a"],
    "components": {"r2": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}}},
    "connections": [["r.b", "r2.a"], ["r2.b", "vol.a"]],
    "outputs": ["vol.a.p", "r2.a.p"]})");
  const auto net = netlists::LoadNetlistFile(derived, {}, DefaultRegistry());
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // Two equal restrictions in series: at t = 0 the middle node is at P/2.
  EXPECT_NEAR(tr[1][0], 5e5, 1.0);
  EXPECT_NEAR(tr[0][0], 0.0, 1e-6);
  const std::string bad = dir.Write("bad.json", R"({"extends": "base.json", "disconnect": ["vol.b"]})");
  EXPECT_THROW(netlists::LoadNetlistFile(bad, {}, DefaultRegistry()), core::InputError);
}

// Three levels: each level's parameters, component params and simulation keys override
// the level below; a component added in the middle and deleted on top is gone.
TEST(Extends, NestedThreeLevels) {
  testing::TempDir dir;
  dir.Write("base.json", kBase);
  dir.Write("middle.json", R"({
    "extends": "base.json",
    "parameters": {"P": "20 bar"},
    "components": {"r2": {"type": "hydraulic.LaminarRestriction", "params": {"G": 3e-11}}},
    "connections": [["src.a", "r2.a"], ["r2.b", "vol.a"]],
    "simulation": {"t_end": 0.3}})");
  const std::string top = dir.Write("top.json", R"({
    "extends": "middle.json",
    "parameters": {"G": 4e-11},
    "components": {"r2": null},
    "outputs": ["vol.a.p", "src.a.q"]})");
  const auto net = netlists::LoadNetlistFile(top, {}, DefaultRegistry());
  EXPECT_EQ(net.simulation.t_end, 0.3);          // from the middle
  EXPECT_EQ(net.simulation.output_interval, 0.05);  // from the base
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  // Empty volume at t = 0: only r (G = 4e-11 from the top) at P = 20 bar (from the middle).
  EXPECT_NEAR(tr[1][0], -4e-11 * 20e5, 1e-12);  // IDACalcIC: 1e-8 relative
}

TEST(Extends, DisconnectWithoutExtendsIsAnError) {
  try {
    testing::Load(R"({"disconnect": ["vol.a"],)" + std::string(kBase).substr(1));
    FAIL() << "disconnect without extends accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disconnect: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no \"extends\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydromech
