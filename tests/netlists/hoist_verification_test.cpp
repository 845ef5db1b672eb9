// Verification of the friction hoist (components/hoist/) against closed forms: the rigid
// stop under a constant brake torque (distance v^2/(2a), time v/a, the energy balance),
// the elastic rope's natural frequency sqrt(k/M), and the elastic hoist against the rigid
// one. The example double-skip hoist: r = 2 m, J = 3e5 kg m^2, skips 25 t, payload 30 t in
// skip 1, 6 head ropes of 6.5 kg/m and EA = 75 MN, balanced tail ropes; skip 1 at 100 m
// lowering at 12 m/s (w = 6 rad/s), skip 2 at 1000 m, loop depth 1110 m.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hydromech {
namespace {

constexpr double kG = 9.81, kR = 2.0, kW0 = 6.0, kJ = 3e5, kM1 = 55e3, kM2 = 25e3, kRope = 6 * 6.5;
constexpr double kL1 = 100.0, kL2 = 1000.0, kH = 1110.0, kNEA = 6 * 7.5e7;
// 8 brake.Disc calipers, mu 0.4, DB 3 m, wl 0.3 m: TB = 8 * 2 * 0.4 * FC * (3 - 0.3)/2.
constexpr double kFC = 1.5e5, kTB = 8 * 0.4 * kFC * 2.7;

std::string Num(double v) { return std::to_string(v); }

// The brake on the hub: clamping force constant from t = 0, stick-slip holds at standstill
// (d_stick 5e7 N m s/rad: the stuck contact damped at 0.8 of critical on J_eq, which the
// tensions' dw/dt would otherwise ring with at sqrt(k_stick / J_eq) = 32 rad/s).
const std::string kBrake = R"(
      "fc": {"type": "signal.Constant", "params": {"k": )" + Num(kFC) + R"(}},
      "disc": {"type": "brake.Disc", "count": 8, "params": {"mu": 0.4, "DB": "3 m", "d_stick": 5e7}},)";

double JEq() { return kJ + kR * kR * (kM1 + kM2 + kRope * (kL1 + kL2) + kRope * (2 * kH - kL1 - kL2)); }

/// The angular deceleration of the rigid hoist: (TB - g r (M1 - M2)) / J_eq (balanced ropes).
double Deceleration() { return (kTB - kG * kR * (kM1 - kM2)) / JEq(); }

/// First output time where column w has fallen to 1e-3 rad/s (1.4 ms before the stop at
/// 0.73 rad/s^2; the stuck disc then holds the shaft within a few 1e-4 rad/s).
double StopTime(const testing::Trajectory& tr, size_t w) {
  for (size_t i = 1; i < tr.t.size(); ++i) {
    if (tr[w][i] <= 1e-3) return tr.t[i - 1] + tr[w][i - 1] / (tr[w][i - 1] - tr[w][i]) * (tr.t[i] - tr.t[i - 1]);
  }
  return NAN;
}

testing::Trajectory RigidStop() {
  const auto net = testing::Load(R"({
    "components": {)" + kBrake + R"(
      "hoist": {"type": "hoist.RigidHoist", "params": {"J": 3e5, "r": 2, "M1": 55000, "M2": 25000,
        "n_h": 6, "m_h": 6.5, "n_t": 6, "m_t": 6.5, "L1_0": 100, "L2_0": 1000, "H": 1110, "w0": 6}}
    },
    "connections": [["fc.y", "disc.FC"], ["disc.flange", "hoist.hub"]],
    "simulation": {"t_end": 10, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["hoist.w", "hoist.z1", "disc.flange.tau", "hoist.T1", "hoist.T2", "hoist.margin"]
  })");
  return testing::Simulate(net, testing::OptionsOf(net));
}

// (a) Constant deceleration a = r (TB - g r (M1 - M2)) / J_eq: t = v/a, s = v^2 / (2a).
TEST(HoistVerification, RigidStopAgainstClosedForm) {
  const testing::Trajectory tr = RigidStop();
  const double alpha = Deceleration(), a = kR * alpha, v = kR * kW0;
  const double t_stop = StopTime(tr, 0), distance = tr[1].back() - kL1;
  RecordProperty("t_stop", std::to_string(t_stop));
  RecordProperty("distance", std::to_string(distance));
  EXPECT_NEAR(t_stop, v / a, 0.005 * v / a);
  EXPECT_NEAR(distance, v * v / (2 * a), 0.005 * v * v / (2 * a));
  EXPECT_NEAR(tr[0].back(), 0.0, 1e-6);  // held at standstill
  // Mid-stop: the tensions of the rigid dynamics and their margin, T1/T2 = 2.0.
  const size_t mid = tr.t.size() / 4;
  const double L1 = tr[1][mid], m1 = kM1 + kRope * L1 + kRope * (kH - L1), m2 = kM2 + kRope * (kL1 + kL2 - L1) +
                                                                                kRope * (kH - kL1 - kL2 + L1);
  EXPECT_NEAR(tr[3][mid], m1 * (kG + a), 1e-6 * m1 * kG);
  EXPECT_NEAR(tr[4][mid], m2 * (kG - a), 1e-6 * m2 * kG);
  EXPECT_NEAR(tr[5][mid], std::exp(0.25 * M_PI) - tr[3][mid] / tr[4][mid], 1e-9);
  std::printf("rigid stop: t = %.4f s (closed form %.4f), s = %.4f m (%.4f), T1/T2 = %.4f\n", t_stop, v / a,
              distance, v * v / (2 * a), tr[3][mid] / tr[4][mid]);
}

// (b) Kinetic + potential energy released = brake work, integral of TB w (trapezoid, 1 ms).
TEST(HoistVerification, RigidStopEnergyBalance) {
  const testing::Trajectory tr = RigidStop();
  double work = 0.0;
  for (size_t i = 1; i < tr.t.size(); ++i) {
    work += 0.5 * (tr[2][i] * tr[0][i] + tr[2][i - 1] * tr[0][i - 1]) * (tr.t[i] - tr.t[i - 1]);
  }
  const double distance = tr[1].back() - kL1;
  const double released = 0.5 * JEq() * kW0 * kW0 + kG * (kM1 - kM2) * distance;  // balanced ropes
  std::printf("energy: brake work %.6g J, kinetic + potential %.6g J\n", work, released);
  EXPECT_NEAR(work, released, 0.005 * released);
}

// (c) A skip on 1000 m of one rope from a fixed top, released 0.1 m below its static
// position: k = EA / L0, M_total = skip + the rope's lower half (lumped), undamped.
TEST(HoistVerification, ElasticRopeNaturalFrequency) {
  const double k = 7.5e7 / 1000.0, M = 25e3, M_total = M + 6.5 * 1000.0 / 2, s_eq = M * kG / k;
  const auto net = testing::Load(R"({
    "components": {
      "top": {"type": "mechanical.Fixed"},
      "rope": {"type": "hoist.Rope", "params": {"EA": 7.5e7, "m": 6.5, "L0": 1000, "c": 0}},
      "skip": {"type": "hoist.Conveyance", "params": {"M": 25000, "s0": )" + Num(s_eq + 0.1) + R"(}}
    },
    "connections": [["top.flange", "rope.top"], ["rope.bottom", "skip.rope"]],
    "simulation": {"t_end": 20, "rtol": 1e-8, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["skip.rope.s", "rope.T"]
  })");
  const testing::Trajectory tr = testing::Simulate(net, testing::OptionsOf(net));
  std::vector<double> crossings;
  for (size_t i = 1; i < tr.t.size(); ++i) {
    const double a = tr[0][i - 1] - s_eq, b = tr[0][i] - s_eq;
    if ((a < 0) != (b < 0)) crossings.push_back(tr.t[i - 1] + a / (a - b) * (tr.t[i] - tr.t[i - 1]));
  }
  ASSERT_GE(crossings.size(), 6u);
  const double period = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double w = 2 * M_PI / period, w_exact = std::sqrt(k / M_total);
  std::printf("rope: w = %.5f rad/s, sqrt(k/M_total) = %.5f rad/s\n", w, w_exact);
  EXPECT_NEAR(w, w_exact, 0.01 * w_exact);
}

/// Static stretch of a head rope of length L0 holding M and the tail below z0:
/// e = g (M + n m (H - z0 - e)) L0 / (n EA).
double Stretch(double M, double L0) { return kG * (M + kRope * (kH - L0)) * L0 / (kNEA + kG * kRope * L0); }

// (d) The elastic hoist (Pulley, two Ropes, two Conveyances, TailRope) from statically
// stretched ropes stops like the rigid one. The ropes' upper halves ride on the rim
// (lump "bottom"): the pulley's J takes r^2 n m (L1 + L2) / 2, so that the inertia is the
// rigid hoist's J_eq.
TEST(HoistVerification, ElasticHoistStopsLikeTheRigidOne) {
  const std::string rope = R"("type": "hoist.Rope", "params": {"n": 6, "EA": 7.5e7, "m": 6.5, "zeta": 0.02, "lump": "bottom", )";
  const auto net = testing::Load(R"({
    "components": {)" + kBrake + R"(
      "pulley": {"type": "hoist.Pulley", "params": {"J": )" + Num(kJ + kR * kR * kRope * (kL1 + kL2) / 2) + R"(, "r": 2, "w0": 6}},
      "rope1": {)" + rope + R"("L0": 100, "M": 55000, "v0": 12}},
      "rope2": {)" + rope + R"("L0": 1000, "M": 25000, "v0": -12}},
      "skip1": {"type": "hoist.Conveyance", "params": {"M": 25000, "payload": 30000, "v0": 12, "s0": )" +
                                 Num(Stretch(kM1, kL1)) + R"(}},
      "skip2": {"type": "hoist.Conveyance", "params": {"M": 25000, "v0": -12, "s0": )" + Num(Stretch(kM2, kL2)) + R"(}},
      "tail": {"type": "hoist.TailRope", "params": {"n": 6, "m": 6.5, "H": 1110, "z1_0": 100, "z2_0": 1000, "v0": 12}}
    },
    "connections": [["fc.y", "disc.FC"], ["disc.flange", "pulley.hub"], ["pulley.side1", "rope1.top"],
                    ["pulley.side2", "rope2.top"], ["rope1.bottom", "skip1.rope", "tail.a"],
                    ["rope2.bottom", "skip2.rope", "tail.b"]],
    "simulation": {"t_end": 12, "rtol": 1e-7, "atol": 1e-8, "output_interval": "1 ms", "init": "given"},
    "outputs": ["pulley.w", "pulley.hub.phi", "skip1.v", "pulley.margin", "rope1.T", "rope2.T"]
  })");
  const testing::Trajectory tr = testing::Simulate(net, testing::OptionsOf(net));
  const double alpha = Deceleration(), t_rigid = kW0 / alpha, s_rigid = kR * kW0 * kW0 / (2 * alpha);
  const double t_stop = StopTime(tr, 0), distance = kR * tr[1].back();
  double min_margin = INFINITY, max_T1 = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) min_margin = std::min(min_margin, tr[3][i]), max_T1 = std::max(max_T1, tr[4][i]);
  std::printf("elastic stop: t = %.4f s (rigid %.4f), pulley travel %.4f m (rigid %.4f), min margin %.3f, "
              "max rope1 T %.4g N\n", t_stop, t_rigid, distance, s_rigid, min_margin, max_T1);
  EXPECT_NEAR(t_stop, t_rigid, 0.03 * t_rigid);
  EXPECT_NEAR(distance, s_rigid, 0.03 * s_rigid);
  EXPECT_GT(tr[2][tr.t.size() / 10], 0.0);  // skip 1 still going down early in the stop
  EXPECT_NEAR(tr[0].back(), 0.0, 1e-3);       // held by the stuck disc
}

}  // namespace
}  // namespace hydromech
