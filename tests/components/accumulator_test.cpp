// hydraulic.Accumulator against the closed forms of docs/hydraulic-laws.md:
// the charging curve V_L(p) = V_T [1 - ((p_pr + p_atm)/(p + p_atm))^(1/n)], the
// polytropic law p V^n = const along a simulated charge, the empty and full stops,
// the capacitance V_G/(n (p + p_atm)), and the thermal time-constant model relaxing
// from the adiabat to the isotherm.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "component_eval.hpp"
#include "components/hydraulic/accumulator.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

constexpr double kAtm = 101325.0;

using hydraulic::Accumulator;
using testing::ExpectRejected;
using testing::MakeComponent;

double ChargingCurve(double p, double v_t, double p_pre, double n) {
  return v_t * (1.0 - std::pow((p_pre + kAtm) / (p + kAtm), 1.0 / n));
}

TEST(Accumulator, ChargingCurveIsPolytropic) {
  for (double n : {1.0, 1.2, 1.4}) {
    const auto acc = MakeComponent<Accumulator>({{{"V0", 2e-3}, {"p_pre", 60e5}, {"n", n}}, {}, {}});
    for (double p : {61e5, 80e5, 100e5, 145e5, 200e5}) {
      const double v = acc.VolumeAt(p);
      EXPECT_NEAR(v, ChargingCurve(p, 2e-3, 60e5, n), 1e-9 * 2e-3) << "n = " << n << ", p = " << p;
      // The residual p_a - p_L vanishes there.
      const auto f = testing::Residual(acc, {p, v});
      EXPECT_NEAR(f[1], 0.0, 1e-9);
    }
  }
}

TEST(Accumulator, HoldsNoFluidBelowPrechargeAndStopsWhenFull) {
  const auto acc = MakeComponent<Accumulator>({{{"V0", 2e-3}, {"p_pre", 60e5}}, {}, {}});
  const double v_c = acc.liquid_capacity();
  EXPECT_NEAR(v_c, 0.95 * 2e-3, 1e-15);  // V_dead = 0.05 V0 by default
  for (double p : {0.0, 30e5, 59.9e5}) {
    const double v = acc.VolumeAt(p);
    EXPECT_LE(v, 0.0) << p;
    EXPECT_GT(v, -1e-3 * v_c) << p;  // only the stop compliance
  }
  // p_full = (p_pr + p_atm)(V_T/V_dead)^n - p_atm; beyond it the stop holds V_L within 1e-3 V_C.
  const double p_full = (60e5 + kAtm) * std::pow(20.0, 1.4) - kAtm;
  EXPECT_NEAR(acc.VolumeAt(0.999 * p_full), ChargingCurve(0.999 * p_full, 2e-3, 60e5, 1.4), 1e-9 * v_c);
  const double v_over = acc.VolumeAt(2.0 * p_full);
  EXPECT_GT(v_over, v_c);
  EXPECT_LT(v_over, v_c * (1.0 + 1.1e-3));  // K_s keeps the penetration near 1e-3 V_C per p_full
}

TEST(Accumulator, CapacitanceBetweenTheStops) {
  const auto acc = MakeComponent<Accumulator>({{{"V0", 2e-3}, {"p_pre", 60e5}}, {}, {}});
  for (double p : {80e5, 145e5}) {
    const double h = 1e3;
    const double c_num = (acc.VolumeAt(p + h) - acc.VolumeAt(p - h)) / (2 * h);
    const double v_g = 2e-3 - acc.VolumeAt(p);
    EXPECT_NEAR(c_num, v_g / (1.4 * (p + kAtm)), 1e-6 * c_num);
  }
}

std::string ChargeNetlist(double n, double p_src, double p0, const std::string& extra = "") {
  return R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": )" +
         std::to_string(p_src) + R"(}},
      "o": {"type": "hydraulic.Orifice", "params": {"d": "3 mm"}},
      "acc": {"type": "hydraulic.Accumulator", "params": {"V0": "1 L", "p_pre": "50 bar", "n": )" +
         std::to_string(n) + R"(, "p0": )" + std::to_string(p0) + extra + R"(}}
    },
    "connections": [["src.a", "o.a"], ["o.b", "acc.a"]],
    "simulation": {"t_end": 5.0, "rtol": 1e-9, "atol": 1e-9, "output_interval": "20 ms", "init": "given"},
    "outputs": ["acc.a.p", "acc.V", "o.a.q"]
  })";
}

// A charge from 60 to 150 bar and a discharge to 20 bar through an orifice: the
// state stays on p V_G^n = const (the stops are not reached) for n = 1.4 and 1.
TEST(Accumulator, SimulatedChargeAndDischargeFollowPVnConstant) {
  for (double n : {1.4, 1.0}) {
    for (auto [p_src, p0] : {std::pair{150e5, 60e5}, std::pair{55e5, 150e5}}) {
      const auto net = testing::Load(ChargeNetlist(n, p_src, p0));
      const auto tr = testing::Simulate(net, testing::OptionsOf(net));
      const double inv0 = (tr[0][0] + kAtm) * std::pow(1e-3 - tr[1][0], n);
      for (size_t i = 0; i < tr.t.size(); ++i) {
        const double inv = (tr[0][i] + kAtm) * std::pow(1e-3 - tr[1][i], n);
        ASSERT_NEAR(inv, inv0, 1e-6 * inv0) << "n = " << n << ", t = " << tr.t[i];
      }
      EXPECT_NEAR(tr[0].back(), p_src, 1e-3 * p_src);  // charged to the source pressure
      EXPECT_NEAR(tr[1].back(), ChargingCurve(p_src, 1e-3, 50e5, n), 1e-5 * 1e-3);
    }
  }
}

// Discharged to tank pressure from 100 bar: it delivers exactly its liquid volume
// V_L(100 bar) and then sits on the empty stop.
TEST(Accumulator, DischargeBelowPrechargeDeliversItsWholeVolume) {
  const auto net = testing::Load(ChargeNetlist(1.4, 0.0, 100e5));
  auto opt = testing::OptionsOf(net);
  opt.t_end = 5.0;
  const auto tr = testing::Simulate(net, opt);
  EXPECT_NEAR(tr[1][0], ChargingCurve(100e5, 1e-3, 50e5, 1.4), 1e-9);
  EXPECT_LT(tr[0].back(), 1e5);  // the port pressure has fallen below the pre-charge
  EXPECT_LE(tr[1].back(), 0.0);
  EXPECT_GT(tr[1].back(), -1e-4 * 1e-3);  // only the stop compliance p_pre/K_s plus half the smoothing width
}

// stop_width = 0: the empty stop is exact and an event. On it the gas volume is V_T (the
// gas at its pre-charge) and only the stop's compliance remains: p = p_pre + K_s V_L.
TEST(Accumulator, ExactEmptyStopIsAnEvent) {
  const auto net = testing::Load(ChargeNetlist(1.4, 0.0, 100e5, R"(, "stop_width": 0, "K_s": 1e13)"));
  solvers::SolverStats stats;
  const auto tr = testing::Simulate(net, testing::OptionsOf(net), &stats);
  EXPECT_GE(stats.events, 1);
  EXPECT_NEAR(tr[1][0], ChargingCurve(100e5, 1e-3, 50e5, 1.4), 1e-9);
  ASSERT_LT(tr[1].back(), 0.0);
  EXPECT_NEAR(tr[1].back(), (tr[0].back() - 50e5) / 1e13, 1e-9 * 50e5 / 1e13);
}

// Thermal time constant (Pourmovahed & Otis): a fast charge (neck time constant
// ~ 40 ms) against tau_th = 20 s follows the adiabat; after many tau_th the gas is
// back at the wall temperature and the volume is the isothermal one.
TEST(Accumulator, ThermalTimeConstantRelaxesFromAdiabatToIsotherm) {
  const auto net = testing::Load(R"({
    "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
    "components": {
      "src": {"type": "hydraulic.PressureSource", "params": {"p": "150 bar"}},
      "acc": {"type": "hydraulic.Accumulator",
              "params": {"V0": "1 L", "p_pre": "50 bar", "n": 1.4, "p0": "80 bar", "G_in": 1e-9, "tau_th": "20 s"}}
    },
    "connections": [["src.a", "acc.a"]],
    "simulation": {"t_end": 400, "rtol": 1e-8, "atol": 1e-8, "output_interval": "0.1 s", "init": "given"},
    "outputs": ["acc.V", "acc.phi"]
  })");
  const auto tr = testing::Simulate(net, testing::OptionsOf(net));
  const double pre_abs = 50e5 + kAtm, p0_abs = 80e5 + kAtm, p1_abs = 150e5 + kAtm;
  const double vg0 = 1e-3 * pre_abs / p0_abs;                 // isothermal start at the wall temperature
  const double vg_adiabat = vg0 * std::pow(p0_abs / p1_abs, 1.0 / 1.4);
  const double vg_isotherm = 1e-3 * pre_abs / p1_abs;
  EXPECT_NEAR(1e-3 - tr[0][0], vg0, 1e-9);
  // At 0.5 s (12 neck time constants, 2.5 % of tau_th) close to the adiabat.
  const size_t i_fast = 5;
  ASSERT_NEAR(tr.t[i_fast], 0.5, 1e-9);
  const double vg_fast = 1e-3 - tr[0][i_fast];
  EXPECT_NEAR(vg_fast, vg_adiabat, 0.05 * (vg_adiabat - vg_isotherm));
  EXPECT_GT(vg_fast, vg_isotherm + 0.9 * (vg_adiabat - vg_isotherm));
  EXPECT_NEAR(1e-3 - tr[0].back(), vg_isotherm, 1e-5 * vg_isotherm);
  // phi -> (V_G/V_T)^(n-1) at the wall temperature.
  EXPECT_NEAR(tr[1].back(), std::pow(vg_isotherm / 1e-3, 0.4), 1e-5);
}

TEST(Accumulator, ParameterChecks) {
  ExpectRejected<Accumulator>({{{"V0", 1e-3}, {"p_pre", 50e5}, {"V_dead", 1e-3}}, {}, {}},
                              "components.c.params.V_dead: must be below V0");
  ExpectRejected<Accumulator>({{{"V0", 0.0}, {"p_pre", 50e5}}, {}, {}}, "components.c.params.V0: must be positive");
  ExpectRejected<Accumulator>({{{"V0", 1e-3}, {"p_pre", 50e5}, {"tau_th", 0.0}}, {}, {}},
                              "components.c.params.tau_th: must be positive");
  ExpectRejected<Accumulator>({{{"V0", 1e-3}, {"p_pre", 50e5}, {"G_in", -1e-9}}, {}, {}},
                              "components.c.params.G_in: must be positive");
  ExpectRejected<Accumulator>({{{"V0", 1e-3}, {"p_pre", 50e5}, {"K_s", 0.0}}, {}, {}},
                              "components.c.params.K_s: must be positive");
}

}  // namespace
}  // namespace hydromech
