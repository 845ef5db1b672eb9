// --set (netlists::Override) of each kind of value, checked against the closed form of a
// volume charged from a pressure source through a laminar restriction:
// p(t) = P (1 - exp(-t / tau)), tau = n V / (G beta) for n volumes in parallel (count n).
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

constexpr double kBeta = 1.8e9;

// A subcircuit "lib.Charge" (restriction + volume) with its own parameter G, instanced
// n times (a netlist parameter), fed by a table (text parameter: its interpolation).
const char* kNetlist = R"({
  "parameters": {"n": 1},
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "subcircuits": {"lib.Charge": {
    "ports": {"in": "r.a"},
    "parameters": {"G": 1e-11},
    "components": {"r": {"type": "hydraulic.LaminarRestriction", "params": {"G": "G"}},
                   "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
    "connections": [["r.b", "vol.a"]]}},
  "components": {
    "u": {"type": "signal.Table", "params": {"points": [[0, "100 bar"], [1, "100 bar"]], "interpolation": "hold"}},
    "src": {"type": "hydraulic.PressureSource"},
    "c": {"type": "lib.Charge", "count": "n"}
  },
  "connections": [["u.y", "src.p_in"], ["src.a", "c.in"]],
  "simulation": {"t_end": 0.2, "rtol": 1e-9, "atol": 1e-9, "output_interval": 0.01, "init": "given"},
  "outputs": [{"name": "p", "var": "c.vol.a.p"}, {"name": "u", "var": "u.y"}, {"name": "q", "var": "src.a.q"}]
})";

// Largest deviation from P (1 - exp(-t/tau)) relative to P.
double DeviationFromCharge(const netlists::LoadedNetlist& net, double P, double tau) {
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  double worst = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    worst = std::max(worst, std::abs(tr[0][i] - P * (1.0 - std::exp(-tr.t[i] / tau))) / P);
  }
  return worst;
}

TEST(Overrides, NetlistParameterInACount) {
  const double tau1 = 1e-3 / (1e-11 * kBeta);
  EXPECT_LT(DeviationFromCharge(testing::Load(kNetlist), 100e5, tau1), 1e-6);
  // Three volumes in parallel through three restrictions: the same tau per branch, three
  // times the source's flow.
  const auto three = testing::Load(kNetlist, {{"n", "3"}});
  EXPECT_LT(DeviationFromCharge(three, 100e5, tau1), 1e-6);
  const auto tr1 = testing::Simulate(testing::Load(kNetlist), testing::OptionsOf(three));
  const auto tr3 = testing::Simulate(three, testing::OptionsOf(three));
  EXPECT_NEAR(tr3[2][5], 3.0 * tr1[2][5], 1e-9 * std::abs(tr1[2][5]));
}

TEST(Overrides, SubcircuitInstanceParameter) {
  // c.G doubled: tau halved.
  const auto net = testing::Load(kNetlist, {{"c.G", "2e-11"}});
  EXPECT_LT(DeviationFromCharge(net, 100e5, 1e-3 / (2e-11 * kBeta)), 1e-6);
  EXPECT_GT(DeviationFromCharge(net, 100e5, 1e-3 / (1e-11 * kBeta)), 0.1);  // not the old tau
}

TEST(Overrides, TextAndTableParameters) {
  // A ramp 0 -> 100 bar over 1 s as a linear table: u(0.1) = 10 bar; as hold it is 0.
  const std::string ramp = R"([[0, 0], [1, "100 bar"]])";
  const auto linear = testing::Load(kNetlist, {{"u.points", ramp}, {"u.interpolation", "\"linear\""}});
  const auto hold = testing::Load(kNetlist, {{"u.points", ramp}, {"u.interpolation", "\"hold\""}});
  const auto tl = testing::Simulate(linear, testing::OptionsOf(linear));
  const auto th = testing::Simulate(hold, testing::OptionsOf(hold));
  ASSERT_NEAR(tl.t[10], 0.1, 1e-12);
  EXPECT_NEAR(tl[1][10], 10e5, 1e-6);
  EXPECT_EQ(th[1][10], 0.0);
  // A text parameter outside its allowed values is bad input naming the component.
  try {
    testing::Load(kNetlist, {{"u.interpolation", "\"cubic\""}});
    FAIL() << "cubic interpolation accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components.u.params.interpolation"), std::string::npos) << e.what();
  }
}

TEST(Overrides, UnknownTargetsAreBadInput) {
  for (const char* name : {"m", "c.H", "x.G"}) {
    EXPECT_THROW(testing::Load(kNetlist, {{name, "1"}}), core::InputError) << name;
  }
}

}  // namespace
}  // namespace hydromech
