// The complete 5-mass caliper half (thesis 3.4.1, fig. 3.34; netlists/library/caliper_half_full.json)
// against its closed-form static analysis and against the simplified half (3.144), on the
// netlists of examples/full_caliper.sh (docs/full-caliper.md, "Static analysis" derives the
// estimates used here):
//  - at p = 0 every element of the force path carries the preload F0 (3.159) and every body
//    is at 0;
//  - the unit is pushed inward (gap e opens) at p_t, where F_L(x1) = dA p and
//    F_stack(S_pre + x2 - x1) = (A + dA) p with the support chain unloaded;
//  - the release pressure is pr = F_stack(S_pre + eps_pre tl + Delta)/A, Delta the series
//    compliance of the support chain plus the backlash (with dA = 0 no backlash is taken up);
//  - below p_t the shoe agrees with the simplified half within the support chain's
//    compliance; above the release the rod relative to the connector plate agrees exactly and
//    the shoe is offset by Delta;
//  - the release/apply steps of scenario 1: the lining lifts off at the static release
//    pressure of each model, the released and re-applied states agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "test_support.hpp"

namespace hydromech {
namespace {

// Defaults of caliper_half_full.json (tables 4.2-4.4 and the documented assumptions).
constexpr double kA = 74.6e-4, kF0 = 75.6e3, kL = 2.0e-3;
constexpr double kE0 = 0.01e9, kEmax = 0.15e9, kTau = 0.08, kWl = 0.300, kHl = 0.2025, kTl = 0.025;
constexpr double kE = 206e9, kNu = 0.3, kDo = 0.125, kDi = 0.064, kH0 = 2.6e-3, kT = 8.0e-3, kNd = 9;
constexpr double kPlate = 5e9, kScrew = 5e9, kThread = 5e9, kYoke = 2e9, kBscrew = 0.10e-3, kBthread = 0.10e-3;
constexpr double kDA = 0.02 * kA;
constexpr double kHalves = 8;  // 2N caliper halves in the stand

double LiningForce(double eps) {  // 3.142
  if (eps <= 0) return 0;
  return kWl * kHl * (kE0 * eps + (kEmax - kE0) * (eps - kTau * (1 - std::exp(-eps / kTau))));
}

double StackForce(double S) {  // Almen-Laszlo 3.130-3.133, S the stack deflection
  const double d = kDo / kDi, pi = std::acos(-1.0);
  const double alpha = (1 / pi) * std::pow((d - 1) / d, 2) / ((d + 1) / (d - 1) - 2 / std::log(d));
  const double C = 4 * kE * std::pow(kT, 4) / ((1 - kNu * kNu) * alpha * kDo * kDo);
  const double s = S / kNd;
  return C * (s / kT) * ((kH0 / kT - s / kT) * (kH0 / kT - s / (2 * kT)) + 1);
}

double Bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(lo) < 0) == (f(mid) < 0)) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

struct Statics {
  double eps_pre, S_pre;
  double pr_simplified;    // F_stack(S_pre + eps_pre tl)/A
  double pr_full;          // with the support chain and the backlash, dA > 0
  double pr_full_dA0;      // dA = 0: the screw contact e stays closed up to the release
  double p_t;              // gap e opens
  double pf_simplified;    // full release (the rear stop): F_stack(S_pre + L)/A
  double chain;            // F0 (1/k_yoke + 1/k_thread + 1/k_screw)
  double Delta(double p) const {  // shoe offset above the release (d, g closed, k_yoke unloaded)
    return chain + kBthread + kBscrew + kDA * p * (1 / kThread + 1 / kScrew + 1 / kPlate);
  }
};

Statics ClosedForm() {
  Statics s{};
  s.eps_pre = Bisect([](double e) { return LiningForce(e) - kF0; }, 1e-9, 1.0);
  s.S_pre = Bisect([](double S) { return StackForce(S) - kF0; }, 0.0, kNd * kH0);
  s.chain = kF0 * (1 / kYoke + 1 / kThread + 1 / kScrew);
  s.pr_simplified = StackForce(s.S_pre + s.eps_pre * kTl) / kA;
  s.pf_simplified = StackForce(s.S_pre + kL) / kA;
  s.pr_full_dA0 = StackForce(s.S_pre + s.eps_pre * kTl + s.chain) / kA;
  double pr = s.pr_simplified;
  for (int i = 0; i < 20; ++i) pr = StackForce(s.S_pre + s.eps_pre * kTl + s.Delta(pr)) / kA;
  s.pr_full = pr;
  s.p_t = Bisect(
      [&](double p) {
        const double eps = Bisect([&](double e) { return LiningForce(e) - kDA * p; }, 0.0, 1.0);
        const double x1 = (eps - s.eps_pre) * kTl;
        return StackForce(s.S_pre + s.chain - x1) - (kA + kDA) * p;
      },
      50e5, 120e5);
  return s;
}

std::string Path(const std::string& rel) { return std::string(HYDROMECH_SOURCE_DIR) + "/" + rel; }

testing::Trajectory RunNetlist(const std::string& netlist, const std::vector<netlists::Override>& overrides,
                        double t_end, double output_interval, std::vector<std::string>* names = nullptr) {
  const auto net = netlists::LoadNetlistFile(Path(netlist), overrides, DefaultRegistry());
  solvers::SimulationOptions opt = testing::OptionsOf(net);
  opt.t_end = t_end;
  opt.output_interval = output_interval;
  if (names) {
    names->clear();
    for (const auto& o : net.outputs) names->push_back(o.name);
  }
  return testing::Simulate(net, opt);
}

size_t Column(const std::vector<std::string>& names, const std::string& name) {
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return k;
  }
  ADD_FAILURE() << "no output column " << name;
  return 0;
}

/// First p (linear interpolation) where column y falls to <= level, from index i0.
double PressureWhereBelow(const testing::Trajectory& tr, size_t p, size_t y, double level, size_t i0 = 1) {
  for (size_t i = std::max<size_t>(i0, 1); i < tr.t.size(); ++i) {
    if (tr[y][i - 1] > level && tr[y][i] <= level) {
      const double w = (tr[y][i - 1] - level) / (tr[y][i - 1] - tr[y][i]);
      return tr[p][i - 1] + w * (tr[p][i] - tr[p][i - 1]);
    }
  }
  return NAN;
}

TEST(FullCaliper, PreloadEquilibriumAtZeroPressure) {
  std::vector<std::string> n;
  const auto tr = RunNetlist("examples/full_caliper_static.json", {{"p_min", "0 bar"}, {"p_max", "0 bar"}}, 1.0, 0.5, &n);
  for (size_t i : {size_t{0}, tr.t.size() - 1}) {
    SCOPED_TRACE("t = " + std::to_string(tr.t[i]));
    EXPECT_NEAR(tr[Column(n, "p_brake")][i], 0.0, 1e-3);
    EXPECT_NEAR(tr[Column(n, "F_clamp")][i] / kHalves, kF0, 1e-6 * kF0);
    for (const char* f : {"F_springs", "F_e", "F_yoke"}) EXPECT_NEAR(tr[Column(n, f)][i], kF0, 1e-6 * kF0) << f;
    for (const char* f : {"F_d", "F_c"}) EXPECT_EQ(tr[Column(n, f)][i], 0.0) << f;
    for (const char* x : {"x_piston", "x_unit", "x_plate", "x_screw", "x_yoke"}) {
      EXPECT_NEAR(tr[Column(n, x)][i], 0.0, 1e-10) << x;  // 0.1 nm
    }
  }
}

struct Ramp {
  testing::Trajectory tr;
  std::vector<std::string> n;
  size_t p, x, F;
};

// The up-ramp 20 -> 145 bar of the static characteristic (60 s, 5 ms output = 0.01 bar).
Ramp UpRamp(const std::string& netlist, const std::vector<netlists::Override>& overrides = {}) {
  Ramp r;
  r.tr = RunNetlist(netlist, overrides, 60.0, 0.005, &r.n);
  r.p = Column(r.n, "p_brake");
  r.x = Column(r.n, "x_piston");
  r.F = Column(r.n, "F_clamp");
  return r;
}

TEST(FullCaliper, ReleasePressureMatchesSeriesSpringEstimate) {
  const Statics cf = ClosedForm();
  // The closed form itself: the simplified value of scenario 3 and a shift of k2 Delta / A.
  EXPECT_NEAR(cf.pr_simplified, 106.69e5, 0.01e5);
  EXPECT_NEAR(cf.pr_full - cf.pr_simplified, 1.67e5, 0.05e5);

  const Ramp s = UpRamp("examples/simplified_caliper_static.json");
  const Ramp f = UpRamp("examples/full_caliper_static.json");
  const double pr_s = PressureWhereBelow(s.tr, s.p, s.F, 0.0);
  const double pr_f = PressureWhereBelow(f.tr, f.p, f.F, 0.0);
  const double p_t = PressureWhereBelow(f.tr, f.p, Column(f.n, "F_e"), 0.0);
  EXPECT_NEAR(pr_s, cf.pr_simplified, 0.03e5);
  EXPECT_NEAR(pr_f, cf.pr_full, 0.03e5);
  EXPECT_NEAR(pr_f - pr_s, cf.pr_full - cf.pr_simplified, 0.03e5);
  EXPECT_NEAR(p_t, cf.p_t, 0.03e5);
  EXPECT_LT(p_t, pr_s);

  // Without the area difference the screw contact e carries the lining force and opens at the
  // release: only the series compliance of yoke, thread and screw head adds to pr.
  const Ramp f0 = UpRamp("examples/full_caliper_static.json", {{"stand.dA", "0"}});
  EXPECT_NEAR(PressureWhereBelow(f0.tr, f0.p, f0.F, 0.0), cf.pr_full_dA0, 0.03e5);
  EXPECT_NEAR(PressureWhereBelow(f0.tr, f0.p, Column(f0.n, "F_e"), 0.0), cf.pr_full_dA0, 0.05e5);
}

/// Column y of an up-ramp at pressure p (linear interpolation; p rises monotonically).
double AtPressure(const Ramp& r, size_t y, double p) {
  const auto& P = r.tr[r.p];
  const size_t i = std::upper_bound(P.begin(), P.end(), p) - P.begin();
  if (i == 0 || i == P.size()) return NAN;
  const double w = (p - P[i - 1]) / (P[i] - P[i - 1]);
  return r.tr[y][i - 1] + w * (r.tr[y][i] - r.tr[y][i - 1]);
}

TEST(FullCaliper, AgreesWithSimplifiedBelowTransferAndAboveRelease) {
  const Statics cf = ClosedForm();
  const Ramp s = UpRamp("examples/simplified_caliper_static.json");
  const Ramp f = UpRamp("examples/full_caliper_static.json");
  ASSERT_EQ(s.tr.t.size(), f.tr.t.size());
  const size_t plate = Column(f.n, "x_plate");
  // Bounds (docs/full-caliper.md): the support chain yields by at most chain = F0 sum(1/k)
  // = 68 um; the shoe follows by the divider k2/(k1 + k2) <= 0.17 (lining tangent >= 24 MN/m,
  // k2 <= 4.9 MN/m) and the lining force changes by at most k2 chain = 330 N.
  const double dx_max = 0.17 * cf.chain, dF_max = 4.9e6 * cf.chain;
  double below_x = 0, below_F = 0, above_rod = 0, above_off = 0;
  size_t n_below = 0, n_above = 0;
  // Compared at equal pressure (the two runs' pressures differ by the pipe lag, < 0.01 bar).
  for (size_t i = 0; i < f.tr.t.size(); ++i) {
    const double p = f.tr[f.p][i];
    ASSERT_NEAR(p, s.tr[s.p][i], 0.05e5) << "t = " << f.tr.t[i];  // same source, same time
    const double xs = AtPressure(s, s.x, p);
    if (std::isnan(xs)) continue;
    if (p < cf.p_t - 1e5) {
      below_x = std::max(below_x, std::abs(f.tr[f.x][i] - xs));
      below_F = std::max(below_F, std::abs(f.tr[f.F][i] - AtPressure(s, s.F, p)) / kHalves);
      ++n_below;
    } else if (p > cf.pr_full + 0.5e5 && std::abs(p - cf.pf_simplified) > 0.1e5) {
      // Released, the shoe floats on the springs: it is the simplified x shifted by the unit's
      // offset Delta(p) = 0.269 mm, and the rod relative to the connector plate (the thesis's
      // sensor) is the simplified x plus the plate screws' stretch dA p / k_plate (0.35 um).
      // On the rear stop (gap c closed, from pf) the plate is the reference: x_rod = x and
      // the shoe is offset by the plate's position Delta(p) - dA p / k_plate. (The kink at
      // pf itself, +-0.1 bar, is left out: interpolating across it is not the model.)
      const double stretch = kDA * p / kPlate;
      const bool on_stop = f.tr[Column(f.n, "F_c")][i] > 0.0;
      above_rod = std::max(above_rod, std::abs(f.tr[f.x][i] - f.tr[plate][i] - xs - (on_stop ? 0.0 : stretch)));
      above_off = std::max(above_off, std::abs(f.tr[f.x][i] - xs - cf.Delta(p) + (on_stop ? stretch : 0.0)));
      ++n_above;
    }
  }
  EXPECT_GT(n_below, 5000u);
  EXPECT_GT(n_above, 2000u);
  EXPECT_LT(below_x, dx_max);
  EXPECT_LT(below_F, dF_max);
  EXPECT_GT(below_x, 1e-6);  // the support chain's compliance is there
  EXPECT_LT(above_rod, 0.05e-6);
  EXPECT_LT(above_off, 0.05e-6);
}

TEST(FullCaliper, ReleaseApplyStepsAgainstSimplified) {
  const Statics cf = ClosedForm();
  std::vector<std::string> ns, nf;
  const auto s = RunNetlist("examples/simplified_caliper_step.json", {}, 24.0, 0.005, &ns);
  const auto f = RunNetlist("examples/full_caliper_step.json", {}, 24.0, 0.005, &nf);
  ASSERT_EQ(s.t.size(), f.t.size());
  const size_t ps = Column(ns, "p_brake"), xs = Column(ns, "x_piston"), Fs = Column(ns, "F_clamp");
  const size_t pf = Column(nf, "p_brake"), xf = Column(nf, "x_piston"), Ff = Column(nf, "F_clamp");
  const size_t plate = Column(nf, "x_plate");
  const auto at = [&](double t) { return static_cast<size_t>(std::lround(t / 0.005)); };
  // Lift-off on the way up at the static release pressure of each model (the pressure rises
  // at about 2 bar/s there: quasi-static). The full caliper lifts off later: it needs 1.7 bar
  // more and the oil that pushes the unit through the backlash.
  const size_t i1 = at(1.0);
  const double lift_s = PressureWhereBelow(s, ps, Fs, 0.0, i1), lift_f = PressureWhereBelow(f, pf, Ff, 0.0, i1);
  EXPECT_NEAR(lift_s, cf.pr_simplified, 0.1e5);
  EXPECT_NEAR(lift_f, cf.pr_full, 0.1e5);
  // Released on the rear stop (11 s): same pressure, the rod on the connector plate where the
  // simplified shoe is on its stop; the shoe offset by Delta.
  const size_t i11 = at(11.0);
  EXPECT_NEAR(f[pf][i11], s[ps][i11], 0.05e5);
  EXPECT_NEAR(f[xf][i11] - f[plate][i11], s[xs][i11], 0.5e-6);
  EXPECT_NEAR(f[xf][i11] - s[xs][i11], cf.Delta(f[pf][i11]), 1e-6);
  // Re-applied at 0 bar (15.9 s) and back at the start pressure (24 s): the unit is back on
  // the screw, the clamping forces agree within the support chain's compliance.
  for (double t : {15.9, 24.0}) {
    const size_t i = at(t);
    SCOPED_TRACE("t = " + std::to_string(t));
    EXPECT_NEAR(f[pf][i], s[ps][i], 0.05e5);
    EXPECT_NEAR(f[Ff][i] / kHalves, s[Fs][i] / kHalves, 4.9e6 * cf.chain);
    EXPECT_GT(f[Column(nf, "F_e")][i], 0.5 * kF0);
    EXPECT_EQ(f[Column(nf, "F_d")][i], 0.0);
  }
}

}  // namespace
}  // namespace hydromech
