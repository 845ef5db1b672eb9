// Disc spring stack (thesis 3.130-3.137) against the numbers of section 4.3.
#include "components/mechanical/disc_spring_stack.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "core/errors.hpp"

namespace hydromech {
namespace {

using mechanical::DiscSpringStack;
using testing::MakeComponent;
using testing::Residual;

// Table 4.4: the caliper's stack of 9 discs.
core::GivenValues Table44(std::map<std::string, double> extra = {}) {
  core::GivenValues g;
  g.reals = {{"E", 206e9}, {"nu", 0.3}, {"Do", 0.125}, {"Di", 0.064}, {"h0", 2.6e-3}, {"t", 8.0e-3}, {"Nd", 9.0}};
  for (const auto& [k, v] : extra) g.reals[k] = v;
  return g;
}

TEST(DiscSpringStack, Equations420To421AlphaAndForceCoefficient) {
  const auto stack = MakeComponent<DiscSpringStack>(Table44());
  EXPECT_NEAR(stack.alpha(), 0.684474, 1e-6);
  EXPECT_NEAR(stack.coefficient(), 3.467919e5, 1.0);
}

TEST(DiscSpringStack, Table47StackForces) {
  const auto stack = MakeComponent<DiscSpringStack>(Table44());
  EXPECT_NEAR(stack.StackForce(16.3e-3), 80150.0, 1.0);  // 1 mm air gap (manufacturer 80100 N)
  EXPECT_NEAR(stack.StackForce(15.3e-3), 75506.0, 1.0);  // 2 mm (75500 N)
  EXPECT_NEAR(stack.StackForce(14.3e-3), 70842.0, 1.0);  // 3 mm (70900 N)
  // (3.133): the stack at S is one disc at S/Nd.
  EXPECT_DOUBLE_EQ(stack.StackForce(15.3e-3), stack.DiscForce(1.7e-3));
}

TEST(DiscSpringStack, Equation3134IsTheDerivativeOf3130) {
  const auto stack = MakeComponent<DiscSpringStack>(Table44());
  for (double s : {0.1e-3, 0.9e-3, 1.7e-3, 2.5e-3}) {
    core::Dual<1> sd(s);
    sd.d[0] = 1.0;
    const double ad = stack.DiscForce(sd).d[0];
    const double h = 1e-9;
    const double fd = (stack.DiscForce(s + h) - stack.DiscForce(s - h)) / (2 * h);
    EXPECT_NEAR(stack.DiscStiffness(s), ad, 1e-10 * ad) << "s = " << s;
    EXPECT_NEAR(stack.DiscStiffness(s), fd, 1e-6 * fd) << "s = " << s;
    EXPECT_NEAR(stack.StackStiffness(9 * s), stack.DiscStiffness(s) / 9, 1e-12 * ad);
  }
}

TEST(DiscSpringStack, PreloadForceIsSolvedAndPushesTheFlangesApart) {
  const auto stack = MakeComponent<DiscSpringStack>(Table44({{"F_pre", 75.6e3}}));
  EXPECT_NEAR(stack.StackForce(stack.preload()), 75.6e3, 1e-6);
  EXPECT_GT(stack.preload(), 15.3e-3);  // 75506 N < 75.6 kN < 80150 N
  EXPECT_LT(stack.preload(), 16.3e-3);
  // At zero flange displacement the stack pushes a towards -s and b towards +s with F_pre.
  const auto f = Residual(stack, {0.0, 0.0}, {0.0, 0.0});
  EXPECT_NEAR(f[0], 75.6e3, 1e-6);
  EXPECT_NEAR(f[1], -75.6e3, 1e-6);
  // Moving b (the shoe) towards -s by 1 mm compresses the stack: S = S_pre + s_a - s_b.
  const auto g = Residual(stack, {0.0, -1e-3}, {0.0, 0.0});
  EXPECT_NEAR(g[0], stack.StackForce(stack.preload() + 1e-3), 1e-9);
  const auto given = MakeComponent<DiscSpringStack>(Table44({{"s_pre", 15.3e-3}}));
  EXPECT_EQ(given.preload(), 15.3e-3);
}

TEST(DiscSpringStack, NoTensionAndPreloadBeyondTheFlatStackIsAnError) {
  const auto stack = MakeComponent<DiscSpringStack>(Table44());
  EXPECT_EQ(stack.StackForce(-1e-3), 0.0);
  EXPECT_EQ(Residual(stack, {-1e-3, 0.0}, {0.0, 0.0})[0], 0.0);
  // The stack is flat at 9 * 2.6 = 23.4 mm, where it gives F(h0).
  const double flat = stack.StackForce(23.4e-3);
  EXPECT_THROW(MakeComponent<DiscSpringStack>(Table44({{"F_pre", 1.01 * flat}})), core::InputError);
  EXPECT_NO_THROW(MakeComponent<DiscSpringStack>(Table44({{"F_pre", 0.99 * flat}})));
  EXPECT_THROW(MakeComponent<DiscSpringStack>(Table44({{"s_pre", 1e-3}, {"F_pre", 1e3}})), core::InputError);
  // h0/t > sqrt(2): the force has a maximum before the flat position (3.134 = 0).
  auto tall = Table44({{"h0", 2.0e-3}, {"t", 1.0e-3}, {"Nd", 1.0}});
  const auto disc = MakeComponent<DiscSpringStack>(tall);
  const double s_max = 2.0e-3 - std::sqrt((4e-6 - 2e-6) / 3.0);
  EXPECT_NEAR(disc.DiscStiffness(s_max), 0.0, 1e-9 * disc.DiscStiffness(0.0));
  tall.reals["F_pre"] = 1.001 * disc.DiscForce(s_max);
  EXPECT_THROW(MakeComponent<DiscSpringStack>(tall), core::InputError);
}

// The declaration says what a parameter set must be; the core's messages name the path.
TEST(DiscSpringStack, InvalidParametersAreRejectedWithThePath) {
  const auto error = [](const core::GivenValues& values) {
    try {
      MakeComponent<DiscSpringStack>(values);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(Table44({{"s_pre", 1e-3}, {"F_pre", 1e3}})),
            "components.c.params.s_pre: give s_pre, or F_pre, not both s_pre and F_pre");
  EXPECT_EQ(error(Table44({{"Nd", 2.5}})), "components.c.params.Nd: expected a whole number, got 2.5");
  EXPECT_EQ(error(Table44({{"Nd", 0.0}})), "components.c.params.Nd: must lie in [1, 10000], got 0");
  EXPECT_EQ(error(Table44({{"Di", 0.125}})), "components.c.params.Di: must be smaller than Do");
  EXPECT_EQ(error(Table44({{"t", 0.0}})), "components.c.params.t: must be positive, got 0 m");
  core::GivenValues model = Table44();
  model.texts["friction_model"] = "coulomb";
  EXPECT_EQ(error(model), R"(components.c.params.friction_model: expected one of "hysteresis", "tanh", got "coulomb")");
}

TEST(DiscSpringStack, Equation3136EdgeFrictionByDirectionOfMotion) {
  const double wR = 0.04;
  core::GivenValues values = Table44({{"F_pre", 75.6e3}, {"wR", wR}, {"v_eps", 1e-4}});
  values.texts["friction_model"] = "tanh";
  const auto stack = MakeComponent<DiscSpringStack>(values);
  // Compressing (s_a - s_b growing) well above v_eps: F/(1 - wR); extending: F/(1 + wR).
  EXPECT_NEAR(Residual(stack, {0.0, 0.0}, {0.0, -0.01})[0], 75.6e3 / (1.0 - wR), 1e-6);
  EXPECT_NEAR(Residual(stack, {0.0, 0.0}, {0.0, 0.01})[0], 75.6e3 / (1.0 + wR), 1e-6);
  EXPECT_NEAR(Residual(stack, {0.0, 0.0}, {0.0, 0.0})[0], 75.6e3, 1e-6);
  // The friction force (3.136) is wR/(1 -+ wR) F, about 3-5 % of F.
  EXPECT_NEAR(Residual(stack, {0.0, 0.0}, {0.0, -0.01})[0] - 75.6e3, wR / (1.0 - wR) * 75.6e3, 1e-6);
}

}  // namespace
}  // namespace hydromech
