// One-sided stop, backlash and regularised Coulomb friction (the contact and
// friction terms F3 and Ff of the caliper equation 3.144).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/mechanical/friction.hpp"
#include "components/mechanical/gap.hpp"
#include "components/mechanical/hard_stop.hpp"

namespace hydromech {
namespace {

using testing::MakeComponent;
using testing::Residual;

// The force the element exerts on the flange is -through.
double ForceOn(const core::ComponentBase& c, double s, double v, int port = 0) {
  std::vector<double> y(c.num_ports(), 0.0), yp(c.num_ports(), 0.0);
  y[port] = s;
  yp[port] = v;
  return -Residual(c, y, yp)[port];
}

TEST(HardStop, Equation3144RearStopMaxZeroMinusKxPlusL) {
  const double K = 10e9, L = 2e-3;  // table 4.2
  const auto stop = MakeComponent<mechanical::HardStop>({{{"K", K}, {"s_stop", -L}, {"side", -1.0}}, {}, {}});
  for (double x : {0.0, -1.9e-3, -2.0e-3, -2.001e-3, -2.1e-3}) {
    EXPECT_NEAR(ForceOn(stop, x, 0.0), std::max(0.0, -K * (x + L)), 1e-6) << "x = " << x;
  }
  // side +1 blocks motion towards +s: pushes back towards -s.
  const auto upper = MakeComponent<mechanical::HardStop>({{{"K", 1e6}, {"s_stop", 1e-3}, {"side", 1.0}}, {}, {}});
  EXPECT_NEAR(ForceOn(upper, 1.5e-3, 0.0), -500.0, 1e-9);
  EXPECT_EQ(ForceOn(upper, 0.5e-3, 0.0), 0.0);
}

TEST(HardStop, SideIsMinusOneOrPlusOne) {
  for (double side : {0.0, 0.5, -2.0}) {
    try {
      MakeComponent<mechanical::HardStop>({{{"K", 1e6}, {"side", side}}, {}, {}});
      ADD_FAILURE() << "side = " << side << " was accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("components.c.params.side: must"), std::string::npos) << e.what();
    }
  }
}

TEST(HardStop, DampingOnlyInContactAndNeverPulling) {
  const auto stop =
      MakeComponent<mechanical::HardStop>({{{"K", 1e6}, {"s_stop", 0.0}, {"side", -1.0}, {"d", 1e4}}, {}, {}});
  EXPECT_EQ(ForceOn(stop, 1e-3, -1.0), 0.0);                    // free, approaching fast: no force
  EXPECT_NEAR(ForceOn(stop, -1e-3, -0.1), 1e3 + 1e3, 1e-9);    // penetrating: K delta + d ddelta/dt
  EXPECT_NEAR(ForceOn(stop, -1e-3, 0.05), 1e3 - 500.0, 1e-9);  // leaving: damping reduces the force
  EXPECT_EQ(ForceOn(stop, -1e-3, 1.0), 0.0);                    // leaving fast: clipped at zero, no pull
}

TEST(Gap, TwoSidedContactOutsideThePlay) {
  const double K = 1e8, play = 2e-3;
  const auto gap = MakeComponent<mechanical::Gap>({{{"play", play}, {"K", K}}, {}, {}});
  // a fixed at 0, b moves: inside +-1 mm nothing; beyond, K times the overlap (tension f > 0 pulls b back).
  EXPECT_EQ(ForceOn(gap, 0.9e-3, 0.0, 1), 0.0);
  EXPECT_EQ(ForceOn(gap, -0.9e-3, 0.0, 1), 0.0);
  EXPECT_NEAR(ForceOn(gap, 1.5e-3, 0.0, 1), -K * 0.5e-3, 1e-6);
  EXPECT_NEAR(ForceOn(gap, -1.5e-3, 0.0, 1), K * 0.5e-3, 1e-6);
  // Reaction on a is opposite.
  const auto f = Residual(gap, {0.0, 1.5e-3}, {0.0, 0.0});
  EXPECT_NEAR(f[0], -f[1], 1e-9);
  const auto damped = MakeComponent<mechanical::Gap>({{{"play", play}, {"K", K}, {"d", 1e6}}, {}, {}});
  EXPECT_EQ(ForceOn(damped, 1.5e-3, -1.0, 1), 0.0);  // separating fast: no sticking
}

TEST(Friction, RegularisedCoulombTanh) {
  const double Fc = 500.0, v_eps = 1e-4;
  const auto fr = MakeComponent<mechanical::Friction>({{{"Fc", Fc}, {"v_eps", v_eps}}, {}, {}});
  EXPECT_NEAR(ForceOn(fr, 0.0, 1e-2, 1), -Fc, 1e-9);  // opposes the sliding of b relative to a
  EXPECT_NEAR(ForceOn(fr, 0.0, -1e-2, 1), Fc, 1e-9);
  EXPECT_NEAR(ForceOn(fr, 0.0, v_eps, 1), -Fc * std::tanh(1.0), 1e-9);
  EXPECT_EQ(ForceOn(fr, 0.0, 0.0, 1), 0.0);
}

TEST(Friction, StaticBelowKineticOrAnUnknownModelIsRejected) {
  const auto error = [](const core::GivenValues& values) {
    try {
      MakeComponent<mechanical::Friction>(values);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({{{"Fc", 500.0}, {"Fs", 400.0}}, {}, {}}),
            "components.c.params.Fs: the static friction force must not be below Fc");
  EXPECT_EQ(error({{{"Fc", 500.0}}, {{"model", "viscous"}}, {}}),
            R"(components.c.params.model: expected one of "stick-slip", "tanh", got "viscous")");
  EXPECT_EQ(error({{{"Fc", 500.0}, {"k_stick", 0.0}}, {}, {}}),
            "components.c.params.k_stick: must be positive, got 0 N/m");
}

}  // namespace
}  // namespace hydromech
