// Tests of the hand-written reference model of the reduced brake system (3.167).
#include "benchmarks/reference/reduced_brake_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/errors.hpp"

namespace hydromech::reference {
namespace {

constexpr double kBar = 1e5;
constexpr double kPi = std::numbers::pi;

using InputTable = std::vector<std::pair<double, double>>;

// Open-loop current steps as in fig. 4.1b/4.4: applied at u = 0, release at +5 %
// (past the rear stop), re-apply at -15 %, back to 0. Release is slow: once the lining
// is free (x < -eps10*tl ~ -0.86 mm) the pressure sits near 110 bar and the net valve
// flow moves the pistons at ~0.3 mm/s, so the stop is reached after ~6.5 s.
const InputTable kScenario = {{0.0, 0.0}, {1.0, 0.05}, {12.0, -0.15}, {16.0, 0.0}};
constexpr double kScenarioEnd = 24.0;
constexpr double kScenarioDt = 0.01;

std::size_t IndexAt(const ReferenceResult& r, double t) {
  const auto it = std::lower_bound(r.t.begin(), r.t.end(), t - 1e-9);
  return static_cast<std::size_t>(it - r.t.begin());
}

TEST(ReducedBrakeReference, PreloadBalancesF0) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  const Preload pre = model.preload();
  std::printf("eps10 = %.9f (lining compression %.4f mm), s20 = %.6f mm\n", pre.eps10,
              pre.eps10 * p.tl * 1e3, pre.s20 * 1e3);
  EXPECT_NEAR(p.wl * p.hl * model.LiningStress(pre.eps10), p.F0, 1e-8 * p.F0);
  EXPECT_NEAR(model.StackForce(pre.s20), p.F0, 1e-8 * p.F0);
  EXPECT_NEAR(model.LiningForce(0.0), p.F0, 1e-8 * p.F0);
  EXPECT_NEAR(model.SpringForce(0.0), p.F0, 1e-8 * p.F0);
  EXPECT_NEAR(model.PistonForce(0.0, 0.0), 0.0, 1e-6);  // (3.159): at rest for x = 0, p = 0
  // The stack force at 15.3 mm is 75506 N < F0, so s20 is slightly above 15.3 mm.
  EXPECT_GT(pre.s20, 15.3e-3);
  EXPECT_LT(pre.s20, 15.4e-3);
  const Preload free_fn = ComputePreload(p);
  EXPECT_EQ(free_fn.eps10, pre.eps10);
  EXPECT_EQ(free_fn.s20, pre.s20);
}

TEST(ReducedBrakeReference, DiscSpringTable47) {
  const ReducedBrakeModel model{ReferenceParameters{}};
  EXPECT_NEAR(model.disc_alpha(), 0.684474, 1e-6);
  EXPECT_NEAR(model.disc_coefficient(), 3.467919e5, 1.0);
  EXPECT_NEAR(model.StackForce(16.3e-3), 80150.0, 1.0);
  EXPECT_NEAR(model.StackForce(15.3e-3), 75506.0, 1.0);
  EXPECT_NEAR(model.StackForce(14.3e-3), 70842.0, 1.0);
  // Tangent stiffness (3.134) is the derivative of (3.130).
  const double s = 1.7e-3, h = 1e-8;
  EXPECT_NEAR(model.DiscStiffness(s), (model.DiscForce(s + h) - model.DiscForce(s - h)) / (2 * h),
              1e-6 * model.DiscStiffness(s));
}

TEST(ReducedBrakeReference, LiningLaw) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  EXPECT_EQ(model.LiningStress(0.0), 0.0);
  EXPECT_EQ(model.LiningStress(-0.01), 0.0);
  // Small strain: modulus E0; large strain: slope Emax (3.142-3.143).
  EXPECT_NEAR(model.LiningModulus(1e-9), p.E0, 1e-3 * p.E0);
  EXPECT_NEAR(model.LiningModulus(10.0), p.Emax, 1e-6 * p.Emax);
  const double e = 0.03, h = 1e-8;
  EXPECT_NEAR(model.LiningModulus(e), (model.LiningStress(e + h) - model.LiningStress(e - h)) / (2 * h),
              1e-6 * model.LiningModulus(e));
}

TEST(ReducedBrakeReference, OrificeLaminarAndTurbulentLimits) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  const double area = 0.5e-6;
  const double dh = std::sqrt(4 * area / kPi);
  const double mu = p.nu * p.rho;
  // (3.100): dQ/d(dp) at 0 = pi delta^2 Dh^3 / (2 mu)
  const double g0 = kPi * p.delta * p.delta * dh * dh * dh / (2 * mu);
  EXPECT_NEAR(model.OrificeFlowDp(area, 0.0), g0, 1e-12 * g0);
  EXPECT_NEAR(model.OrificeFlow(area, 1e-3) / 1e-3, g0, 1e-6 * g0);
  // Sign preserving.
  EXPECT_DOUBLE_EQ(model.OrificeFlow(area, -50 * kBar), -model.OrificeFlow(area, 50 * kBar));
  // (3.89): turbulent limit Q = Cd A sqrt(2 dp / rho) for large dp.
  const double dp = 1e9;
  const double q_turb = p.Cd * area * std::sqrt(2 * dp / p.rho);
  EXPECT_NEAR(model.OrificeFlow(area, dp) / q_turb, 1.0, 2e-3);
  // (3.99) as printed (with its cancellation) agrees with the rewritten form at 100 bar.
  const double k1 = 1 / (p.delta * p.delta), k2 = 1 / (p.Cd * p.Cd), d100 = 100 * kBar;
  const double printed = kPi * dh / (8 * p.rho * k2) *
                         (-k1 * mu + std::sqrt(mu * mu * k1 * k1 + 8 * k2 * p.rho * dh * dh * d100));
  EXPECT_NEAR(model.OrificeFlow(area, d100), printed, 1e-9 * printed);
  // Derivatives against central differences.
  for (double d : {-30 * kBar, -1e3, 2.0, 40 * kBar}) {
    const double hp = 1e-6 * std::max(1.0, std::abs(d));
    EXPECT_NEAR(model.OrificeFlowDp(area, d),
                (model.OrificeFlow(area, d + hp) - model.OrificeFlow(area, d - hp)) / (2 * hp),
                1e-6 * std::abs(model.OrificeFlowDp(area, d)));
    const double ha = 1e-6 * area;
    EXPECT_NEAR(model.OrificeFlowDa(area, d),
                (model.OrificeFlow(area + ha, d) - model.OrificeFlow(area - ha, d)) / (2 * ha),
                1e-6 * std::abs(model.OrificeFlowDa(area, d)));
  }
}

TEST(ReducedBrakeReference, ValveBlockedPortPressure) {
  ReferenceParameters p;
  const ReducedBrakeModel model(p);
  // (4.11)
  EXPECT_NEAR(model.leakage_k(), 0.5 * std::sqrt(0.82 / 0.18) - 1.0, 1e-15);
  // Section 5: critical centre, PA(0) = (PS + PR)/2 with the port blocked.
  EXPECT_NEAR(SteadyPressure(p, 0.0), 0.5 * (p.PS + p.PR), 1e-9 * p.PS);
  EXPECT_NEAR(ValveFlow(p, 0.0, 0.5 * (p.PS + p.PR)), 0.0, 1e-18);
  ReferenceParameters q = p;
  q.PR = 5 * kBar;
  EXPECT_NEAR(SteadyPressure(q, 0.0), 0.5 * (q.PS + q.PR), 1e-9 * q.PS);
  // At x = x0 the fitted ratio is 0.82 for turbulent orifices (3.125); the laminar part of
  // (3.99) shifts it only slightly.
  const double r = SteadyPressure(p, p.x0) / p.PS;
  std::printf("PA(x0)/PS with (3.99) = %.5f (turbulent 3.125: 0.82)\n", r);
  EXPECT_NEAR(r, 0.82, 0.01);
  // Areas: A_SA(0) = A_AT(0) = w x0, all positive (erratum 1), continuous at 0.
  for (double x : {-0.3, -0.02, 0.0, 0.0165, 0.1}) {
    const ValveAreas a = model.Areas(x);
    EXPECT_GT(a.a_sa, 0.0);
    EXPECT_GT(a.a_at, 0.0);
  }
  EXPECT_NEAR(model.Areas(-1e-15).a_sa, p.w * p.x0, 1e-18);
  EXPECT_NEAR(model.Areas(0.0).a_at, p.w * p.x0, 1e-18);
}

TEST(ReducedBrakeReference, AnalyticJacobianMatchesDifferences) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  const std::vector<ReferenceState> states = {
      {-0.02, 0.3, 21 * kBar, -1.2e-4, 1e-3},     // applied, lining and springs
      {0.03, -2.0, 132 * kBar, -2.002e-3, -1e-4}, // on the rear stop
      {-0.17, 5.0, 0.5 * kBar, -1.0e-3, 3e-3},    // lining free, returning
      {0.01, 0.0, 80 * kBar, -5e-4, 0.0},
  };
  const std::array<double, 5> scale = {1e-2, 1.0, 1e5, 1e-4, 1e-3};
  for (const ReferenceState& s : states) {
    const StateJacobian j = model.Jacobian(s);
    for (int c = 0; c < 5; ++c) {
      const double h = 1e-6 * scale[c];
      ReferenceState sp = s, sm = s;
      double* vp[5] = {&sp.x_spool, &sp.v_spool, &sp.p, &sp.x, &sp.v};
      double* vm[5] = {&sm.x_spool, &sm.v_spool, &sm.p, &sm.x, &sm.v};
      *vp[c] += h;
      *vm[c] -= h;
      const StateDerivative fp = model.Derivatives(0.0, sp), fm = model.Derivatives(0.0, sm);
      for (int r = 0; r < 5; ++r) {
        const double fd = (fp[r] - fm[r]) / (2 * h);
        EXPECT_NEAR(j[r][c], fd, 1e-5 * std::abs(fd) + 1e-9) << "row " << r << " col " << c;
      }
    }
  }
}

TEST(ReducedBrakeReference, SteadyStateIsEquilibrium) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  for (double u : {0.0, 0.05, -0.15, 0.02}) {
    const ReferenceState s = model.SteadyState(u);
    const StateDerivative f = model.Derivatives(u, s);
    std::printf("u = %+.3f: spool %+.4f  p = %9.4f bar  x = %+.6f mm\n", u, s.x_spool, s.p / kBar,
                s.x * 1e3);
    EXPECT_DOUBLE_EQ(s.x_spool, u + p.u0);
    EXPECT_NEAR(f[0], 0.0, 1e-12);
    EXPECT_NEAR(f[1], 0.0, 1e-9);
    EXPECT_NEAR(f[2], 0.0, 1e-3);  // Pa/s
    EXPECT_NEAR(f[3], 0.0, 1e-15);
    EXPECT_NEAR(f[4], 0.0, 1e-6);  // m/s^2
  }
  // u = 0: spool at u0 < 0, pressure well below release (p0 = F0/A ~ 101 bar).
  const ReferenceState applied = model.SteadyState(0.0);
  EXPECT_GT(applied.p, 10 * kBar);
  EXPECT_LT(applied.p, 40 * kBar);
  EXPECT_LT(applied.x, 0.0);
  EXPECT_GT(applied.x, -0.5e-3);
  // u = +0.05: pressure above full release, piston on the rear stop.
  const ReferenceState released = model.SteadyState(0.05);
  EXPECT_LT(released.x, -p.L);
  EXPECT_NEAR(released.x, -p.L - (p.A * released.p - model.SpringForce(released.x)) / p.K, 1e-12);
}

TEST(ReducedBrakeReference, RestStaysAtRest) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  const ReferenceState s = model.SteadyState(0.0);
  const ReferenceResult r = SimulateReference(p, {{0.0, 0.0}}, 5.0, 0.5, 1e-8);
  ASSERT_EQ(r.t.size(), 11u);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    EXPECT_NEAR(r.t[i], 0.5 * i, 1e-12);
    EXPECT_NEAR(r.p[i], s.p, 1e-3);
    EXPECT_NEAR(r.x[i], s.x, 1e-12);
  }
  EXPECT_EQ(r.segments, 1);
}

// The spool (3.167a-b) is decoupled and linear: after a step of u at t_b from rest its
// response is the closed-form second-order step response. This checks the hold
// interpolation and that CVODE stops exactly at the breakpoint.
TEST(ReducedBrakeReference, SpoolStepResponseIsExact) {
  const ReferenceParameters p;
  const double tb = 0.3, du = 0.05;
  const ReferenceResult r = SimulateReference(p, {{0.0, 0.0}, {tb, du}}, 0.5, 1e-3, 1e-10);
  ASSERT_EQ(r.segments, 2);
  const double w0 = p.omega0, z = p.zeta, wd = w0 * std::sqrt(1 - z * z);
  double max_err = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double tau = r.t[i] - tb;
    const double expected =
        tau <= 0 ? p.u0
                 : p.u0 + du * (1 - std::exp(-z * w0 * tau) *
                                        (std::cos(wd * tau) + z / std::sqrt(1 - z * z) * std::sin(wd * tau)));
    max_err = std::max(max_err, std::abs(r.x_spool[i] - expected));
  }
  std::printf("spool step: max error %.3e over %zu points\n", max_err, r.t.size());
  EXPECT_LT(max_err, 1e-7);
}

TEST(ReducedBrakeReference, ReleaseAndApplyScenario) {
  const ReferenceParameters p;
  const ReducedBrakeModel model(p);
  const ReferenceResult r = SimulateReference(p, kScenario, kScenarioEnd, kScenarioDt, 1e-8);
  std::printf("scenario rtol 1e-8: %ld steps, %ld rhs, %ld jac, %ld segments, %.4f s\n", r.steps,
              r.rhs_evals, r.jac_evals, r.segments, r.wall_seconds);
  ASSERT_EQ(r.t.size(), static_cast<std::size_t>(kScenarioEnd / kScenarioDt + 0.5) + 1);
  EXPECT_EQ(r.segments, 4);
  for (double t : {0.0, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 8.0, 11.99, 12.1, 12.5, 13.0, 15.99, 17.0, 20.0, 24.0}) {
    const std::size_t i = IndexAt(r, t);
    std::printf("t = %6.2f  spool %+.4f  p = %9.4f bar  x = %+.6f mm  v = %+.3e m/s\n", r.t[i],
                r.x_spool[i], r.p[i] / kBar, r.x[i] * 1e3, r.v[i]);
  }
  const double p_min = *std::min_element(r.p.begin(), r.p.end());
  const double p_max = *std::max_element(r.p.begin(), r.p.end());
  std::printf("p range [%.4f, %.4f] bar\n", p_min / kBar, p_max / kBar);
  EXPECT_GT(p_min, p.PR - 1 * kBar);
  EXPECT_LT(p_max, p.PS);

  // Applied at t = 0 and just before the step.
  const ReferenceState applied = model.SteadyState(0.0);
  EXPECT_NEAR(r.p[IndexAt(r, 1.0)], applied.p, 1e-3);

  // Released (u = +0.05): at the rear stop, compressed by at most A*PS/K, and the
  // pressure at its steady value, above full release.
  const std::size_t ir = IndexAt(r, 11.99);
  const ReferenceState released = model.SteadyState(0.05);
  EXPECT_LT(r.x[ir], -p.L);
  EXPECT_GT(r.x[ir], -p.L - p.A * p.PS / p.K);
  EXPECT_NEAR(r.x[ir], released.x, 1e-7);
  EXPECT_NEAR(r.p[ir], released.p, 0.05 * kBar);
  EXPECT_GT(r.p[ir], 120 * kBar);

  // Re-applied (u = -0.15): pressure near tank, piston back at ~0.
  const std::size_t ia = IndexAt(r, 15.99);
  const ReferenceState reapplied = model.SteadyState(-0.15);
  EXPECT_LT(r.p[ia], 1 * kBar);
  EXPECT_NEAR(r.p[ia], reapplied.p, 0.05 * kBar);
  EXPECT_NEAR(r.x[ia], reapplied.x, 1e-6);
  EXPECT_GT(r.x[ia], -20e-6);

  // Back to u = 0: the pressure recovers toward the u = 0 steady state.
  const std::size_t ie = r.t.size() - 1;
  EXPECT_NEAR(r.t[ie], kScenarioEnd, 1e-12);
  EXPECT_NEAR(r.p[ie], applied.p, 1 * kBar);
  EXPECT_NEAR(r.x[ie], applied.x, 2e-6);
  EXPECT_NEAR(r.v[ie], 0.0, 1e-4);  // at rest up to the lightly damped ringing
}

struct Difference {
  double max_dp = 0.0;  // [Pa]
  double t_at = 0.0;
};

Difference MaxPressureDifference(const ReferenceResult& a, const ReferenceResult& b, double t_from,
                                 double t_to) {
  Difference d;
  EXPECT_EQ(a.t.size(), b.t.size());
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i) {
    if (a.t[i] < t_from || a.t[i] > t_to) continue;
    const double dp = std::abs(a.p[i] - b.p[i]);
    if (dp > d.max_dp) d = {dp, a.t[i]};
  }
  return d;
}

void PrintCost(const char* name, const ReferenceResult& r) {
  std::printf("%s: %ld steps, %ld rhs, %ld jac, %.4f s\n", name, r.steps, r.rhs_evals, r.jac_evals,
              r.wall_seconds);
}

// Steps that stay off the rear stop (release pressure ~105 bar not reached at u = +0.03).
TEST(ReducedBrakeReference, ToleranceConvergenceOffStop) {
  const ReferenceParameters p;
  const InputTable steps = {{0.0, 0.0}, {1.0, 0.03}, {4.0, -0.10}, {7.0, 0.0}};
  const ReferenceResult loose = SimulateReference(p, steps, 10.0, kScenarioDt, 1e-6);
  const ReferenceResult tight = SimulateReference(p, steps, 10.0, kScenarioDt, 1e-9);
  PrintCost("off-stop rtol 1e-6", loose);
  PrintCost("off-stop rtol 1e-9", tight);
  const Difference d = MaxPressureDifference(loose, tight, 0.0, 10.0);
  std::printf("off-stop: max |dp| (1e-6 vs 1e-9) = %.3e bar at t = %.2f\n", d.max_dp / kBar, d.t_at);
  EXPECT_LT(*std::min_element(tight.x.begin(), tight.x.end()), -0.3e-3);
  EXPECT_GT(*std::min_element(tight.x.begin(), tight.x.end()), -p.L);
  EXPECT_LT(d.max_dp, 0.01 * kBar);
}

// The release scenario. The model has almost no damping: on the rear stop the piston
// rings at sqrt(K/m) ~ 2.4 kHz, and off the stop the hydromechanical mode (~300 Hz at
// 130 bar, lower at low pressure where beta_e drops) is damped only by the valve
// conductance (zeta ~ 5e-4). Leaving the stop at re-apply (t = 12 s) excites a pressure
// ringing of ~0.01 bar amplitude that a tight tolerance resolves and rtol 1e-6 damps
// numerically (BDF), so after t = 12 s the 1e-6 solution differs from the 1e-9 one by the
// ringing amplitude (~0.015 bar) rather than by a drift of the mean. Before that, and for
// rtol 1e-8 throughout, the difference is below 0.01 bar.
TEST(ReducedBrakeReference, ToleranceConvergence) {
  const ReferenceParameters p;
  const ReferenceResult loose = SimulateReference(p, kScenario, kScenarioEnd, kScenarioDt, 1e-6);
  const ReferenceResult medium = SimulateReference(p, kScenario, kScenarioEnd, kScenarioDt, 1e-8);
  const ReferenceResult tight = SimulateReference(p, kScenario, kScenarioEnd, kScenarioDt, 1e-9);
  PrintCost("rtol 1e-6", loose);
  PrintCost("rtol 1e-8", medium);
  PrintCost("rtol 1e-9", tight);
  const Difference all = MaxPressureDifference(loose, tight, 0.0, kScenarioEnd);
  const Difference before = MaxPressureDifference(loose, tight, 0.0, 12.0);
  const Difference fine = MaxPressureDifference(medium, tight, 0.0, kScenarioEnd);
  std::printf("1e-6 vs 1e-9: max |dp| = %.3e bar at t = %.2f (t <= 12 s: %.3e bar)\n",
              all.max_dp / kBar, all.t_at, before.max_dp / kBar);
  std::printf("1e-8 vs 1e-9: max |dp| = %.3e bar at t = %.2f\n", fine.max_dp / kBar, fine.t_at);
  EXPECT_LT(before.max_dp, 0.01 * kBar);
  EXPECT_LT(all.max_dp, 0.05 * kBar);  // ringing after leaving the stop, see above
  EXPECT_LT(fine.max_dp, 0.01 * kBar);
}

TEST(ReducedBrakeReference, DifferenceQuotientJacobianAgrees) {
  const ReferenceParameters p;
  ReferenceOptions dq;
  dq.analytic_jacobian = false;
  const InputTable steps = {{0.0, 0.0}, {1.0, 0.03}, {4.0, -0.10}, {7.0, 0.0}};
  const ReferenceResult a = SimulateReference(p, steps, 10.0, 0.1, 1e-8);
  const ReferenceResult b = SimulateReference(p, steps, 10.0, 0.1, 1e-8, dq);
  std::printf("analytic J: %ld steps %ld rhs %ld jac; DQ J: %ld steps %ld rhs %ld jac\n", a.steps,
              a.rhs_evals, a.jac_evals, b.steps, b.rhs_evals, b.jac_evals);
  ASSERT_EQ(a.t.size(), b.t.size());
  for (std::size_t i = 0; i < a.t.size(); ++i) EXPECT_NEAR(a.p[i], b.p[i], 0.01 * kBar);
}

TEST(ReducedBrakeReference, RejectsBadInput) {
  const ReferenceParameters p;
  EXPECT_THROW(SimulateReference(p, {}, 1.0, 0.1, 1e-6), core::InputError);
  EXPECT_THROW(SimulateReference(p, {{1.0, 0.0}, {0.5, 0.1}}, 1.0, 0.1, 1e-6), core::InputError);
  EXPECT_THROW(SimulateReference(p, {{0.0, 0.0}}, -1.0, 0.1, 1e-6), core::InputError);
  EXPECT_THROW(SimulateReference(p, {{0.0, 0.0}}, 1.0, 0.0, 1e-6), core::InputError);
  EXPECT_THROW(SimulateReference(p, {{0.0, 0.0}}, 1.0, 0.1, 0.0), core::InputError);
  ReferenceParameters bad = p;
  bad.PA_x0 = 0.75;  // 4.11 infeasible
  EXPECT_THROW(ReducedBrakeModel{bad}, core::InputError);
  EXPECT_DOUBLE_EQ(HoldInput(kScenario, 0.999), 0.0);
  EXPECT_DOUBLE_EQ(HoldInput(kScenario, 1.0), 0.05);
  EXPECT_DOUBLE_EQ(HoldInput(kScenario, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(HoldInput({{2.0, 0.3}}, 0.0), 0.3);
}

}  // namespace
}  // namespace hydromech::reference
