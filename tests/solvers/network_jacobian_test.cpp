// The assembled Jacobian against central differences of the assembled residual.
// Network::Jacobian adds every component's jets into precomputed CSC positions,
// scaled by the instance's multiplicity (count); ReducedDae::Jacobian gathers the
// remaining rows and columns of it. A wrong weight, a wrong position or a component
// pattern (DeclarePattern) that is too narrow shows here even when each component alone
// is right. Checked at the steady state and at seeded perturbations of it, with the
// modes free, held (core::Discrete from Network::InitialModes, at the steady state and
// at the perturbed state: then a held branch is continued beyond its guard) and
// released (NaN), at t0 and at an input breakpoint with and without the left limit.
// Every pattern entry is compared, and every entry the differences see must lie inside
// the pattern. The differences take, per entry, the step (1e-4 .. 1e-8 of the variable's
// magnitude) whose error estimate is smallest, so that round-off of the large terms of a
// force balance and the C1 points of the orifice law at dp = 0 (an open valve without
// flow at the steady state) do not pass for Jacobian errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "core/reduction.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

/// A dense n x n matrix, row-major.
struct Dense {
  int n = 0;
  std::vector<double> a;
  explicit Dense(int size) : n(size), a(static_cast<size_t>(size) * size, 0.0) {}
  double& operator()(int r, int c) { return a[static_cast<size_t>(r) * n + c]; }
  double operator()(int r, int c) const { return a[static_cast<size_t>(r) * n + c]; }
};

/// Where a DAE is evaluated: the state, the time and the discrete part.
struct Point {
  double t = 0.0;
  std::vector<double> y, yp;
  core::Discrete discrete;
  std::string label;
};

/// Row and column names for the messages; the reduced DAE has no row names.
std::vector<std::string> ColumnNames(const core::Network& net) { return net.variable_names(); }
std::vector<std::string> RowNames(const core::Network& net) {
  std::vector<std::string> names;
  for (int r = 0; r < net.size(); ++r) names.push_back(net.equation_name(r));
  return names;
}
std::vector<std::string> ColumnNames(const core::ReducedDae& dae) {
  std::vector<std::string> names;
  for (int j : dae.variables()) names.push_back(dae.network().variable_names()[j]);
  return names;
}
std::vector<std::string> RowNames(const core::ReducedDae& dae) {
  std::vector<std::string> names;
  for (int r = 0; r < dae.size(); ++r) names.push_back("reduced row " + std::to_string(r));
  return names;
}

/// The magnitude of variable j at the point: the step and the scale of column j.
double ColumnScale(const std::vector<double>& x, const std::vector<double>& nominal, int j) {
  return std::max(std::abs(x[j]), nominal[j]);
}

/// Central differences of F with respect to y (wrt_yp false) or y', the step `step` of
/// each variable's magnitude.
template <typename Dae>
Dense Differences(const Dae& dae, const Point& p, bool wrt_yp, double step) {
  const int n = dae.size();
  Dense d(n);
  std::vector<double> y = p.y, yp = p.yp, fp(n), fm(n);
  std::vector<double>& x = wrt_yp ? yp : y;
  for (int j = 0; j < n; ++j) {
    const double h = step * ColumnScale(wrt_yp ? p.yp : p.y, dae.nominal(), j);
    const double x0 = x[j];
    x[j] = x0 + h;
    dae.Residual(p.t, y.data(), yp.data(), fp.data(), &p.discrete);
    x[j] = x0 - h;
    dae.Residual(p.t, y.data(), yp.data(), fm.data(), &p.discrete);
    x[j] = x0;
    for (int r = 0; r < n; ++r) d(r, j) = (fp[r] - fm[r]) / (2.0 * h);
  }
  return d;
}

/// alpha dF/dy + beta dF/dy' from the DAE's Jacobian, scattered into a dense matrix;
/// `in_pattern` marks the CSC entries.
template <typename Dae>
Dense Assembled(const Dae& dae, const Point& p, double alpha, double beta, std::vector<char>* in_pattern) {
  const int n = dae.size();
  std::vector<double> values(dae.nnz());
  dae.Jacobian(p.t, p.y.data(), p.yp.data(), alpha, beta, values.data(), &p.discrete);
  Dense j(n);
  in_pattern->assign(static_cast<size_t>(n) * n, 0);
  for (int c = 0; c < n; ++c) {
    for (auto k = dae.col_ptr()[c]; k < dae.col_ptr()[c + 1]; ++k) {
      const int r = static_cast<int>(dae.row_index()[k]);
      j(r, c) = values[k];
      (*in_pattern)[static_cast<size_t>(r) * n + c] = 1;
    }
  }
  return j;
}

struct Mismatches {
  int count = 0;
  std::ostringstream first;  // the first few, with names
  void Add(const std::string& what) {
    if (count++ < 6) first << "\n    " << what;
  }
};

/// The differences and the allowed error of each entry of dF/dy and dF/dy' at one point.
struct Parts {
  Dense dy, dyp, tol_y, tol_yp;
};

/// The magnitude of the terms of each row: the residual and each column's linearised
/// change by its magnitude, in both parts (round-off of F is relative to its terms).
template <typename Dae>
std::vector<double> TermScales(const Dae& dae, const Point& p, const Dense& dy, const Dense& dyp) {
  const int n = dae.size();
  std::vector<double> f(n), terms(n);
  dae.Residual(p.t, p.y.data(), p.yp.data(), f.data(), &p.discrete);
  for (int r = 0; r < n; ++r) {
    terms[r] = std::abs(f[r]);
    for (int c = 0; c < n; ++c) {
      terms[r] = std::max(terms[r], std::abs(dy(r, c)) * ColumnScale(p.y, dae.nominal(), c));
      terms[r] = std::max(terms[r], std::abs(dyp(r, c)) * ColumnScale(p.yp, dae.nominal(), c));
    }
  }
  return terms;
}

// Steps of the differences, relative to each variable's magnitude.
constexpr std::array<double, 5> kSteps = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8};

/// Per entry, the differences of the step whose error estimate is the smallest, and the
/// allowed error: 1e-6 relative plus that estimate. The estimate of step k is twice the
/// change to the next smaller step (truncation: at a C1 point such as the orifice law at
/// dp = 0 the error falls only linearly with the step, and the change to a step ten times
/// smaller is 0.9 of it) plus the round-off of the row's terms divided by the step (100
/// times 1e-16 of the term scale): a smooth entry is judged at 1e-6 with the step 1e-6,
/// a C1 point at the step that resolves it.
Dense BestDifferences(const std::vector<Dense>& d, const std::vector<double>& terms, const std::vector<double>& x,
                      const std::vector<double>& nominal, Dense* tol) {
  const int n = d[0].n;
  Dense best(n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      double smallest = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < kSteps.size(); ++k) {
        const size_t other = k + 1 < kSteps.size() ? k + 1 : k - 1;
        const double roundoff = 1e-14 / kSteps[k] * terms[r] / ColumnScale(x, nominal, c);
        const double estimate = 2.0 * std::abs(d[k](r, c) - d[other](r, c)) + roundoff;
        if (!(estimate < smallest)) continue;
        smallest = estimate;
        best(r, c) = d[k](r, c);
        (*tol)(r, c) = 1e-6 * std::abs(d[k](r, c)) + estimate;
      }
    }
  }
  return best;
}

template <typename Dae>
Parts Evaluate(const Dae& dae, const Point& p) {
  const int n = dae.size();
  std::vector<Dense> dy, dyp;
  for (double step : kSteps) {
    dy.push_back(Differences(dae, p, false, step));
    dyp.push_back(Differences(dae, p, true, step));
  }
  const std::vector<double> terms = TermScales(dae, p, dy[2], dyp[2]);
  Parts parts{Dense(n), Dense(n), Dense(n), Dense(n)};
  parts.dy = BestDifferences(dy, terms, p.y, dae.nominal(), &parts.tol_y);
  parts.dyp = BestDifferences(dyp, terms, p.yp, dae.nominal(), &parts.tol_yp);
  return parts;
}

/// Compares alpha dF/dy + beta dF/dy' (assembled) with the differences, entry by entry:
/// inside the pattern the values, outside it the differences must vanish. The tolerance
/// adds those of the two parts, so that a large beta does not hide an error of dF/dy.
template <typename Dae>
void CompareCombination(const Dae& dae, const Point& p, const Parts& parts, double alpha, double beta,
                        Mismatches& m) {
  const int n = dae.size();
  std::vector<char> in_pattern;
  const Dense ad = Assembled(dae, p, alpha, beta, &in_pattern);
  const std::vector<std::string> rows = RowNames(dae), cols = ColumnNames(dae);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double fd = alpha * parts.dy(r, c) + beta * parts.dyp(r, c);
      const double tol = std::abs(alpha) * parts.tol_y(r, c) + std::abs(beta) * parts.tol_yp(r, c);
      const bool inside = in_pattern[static_cast<size_t>(r) * n + c] != 0;
      const double value = inside ? ad(r, c) : 0.0;
      if (std::abs(value - fd) <= tol) continue;  // false for NaN too
      std::ostringstream s;
      s << (inside ? "" : "OUTSIDE THE PATTERN: ") << "(" << rows[r] << ", " << cols[c] << ") alpha " << alpha
        << " beta " << beta << ": assembled " << value << ", differences " << fd << ", tolerance " << tol;
      m.Add(s.str());
    }
  }
}

/// IDA's combinations: dF/dy, dF/dy', and dF/dy + cj dF/dy' for a long and a short step.
template <typename Dae>
void ExpectJacobianMatchesDifferences(const Dae& dae, const Point& p) {
  const Parts parts = Evaluate(dae, p);
  Mismatches m;
  for (const auto& [alpha, beta] : std::vector<std::pair<double, double>>{{1.0, 0.0}, {0.0, 1.0}, {1.0, 1e2}, {1.0, 1e6}}) {
    CompareCombination(dae, p, parts, alpha, beta, m);
  }
  EXPECT_EQ(m.count, 0) << p.label << ": " << m.count << " entries differ" << m.first.str();
}

netlists::LoadedNetlist LoadLibraryNetlist(const std::string& file, const std::vector<netlists::Override>& overrides = {}) {
  return netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/" + file, overrides,
                                   DefaultRegistry());
}

/// t0 and the first input breakpoint after it: where the left limit matters.
std::vector<double> Times(const netlists::LoadedNetlist& net) {
  std::vector<double> times = {net.simulation.t0};
  for (double tb : net.network->Breakpoints(net.simulation.t0, net.simulation.t_end)) {
    if (tb > net.simulation.t0) {
      times.push_back(tb);
      break;
    }
  }
  return times;
}

/// y + (rel |y| + abs nominal) U(-1, 1) per variable, y' likewise around y' (seeded).
void Perturb(std::mt19937& rng, double rel, double abs, const std::vector<double>& nominal, Point& p) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t j = 0; j < p.y.size(); ++j) {
    p.y[j] += (rel * std::abs(p.y[j]) + abs * nominal[j]) * u(rng);
    p.yp[j] += (rel * std::abs(p.yp[j]) + abs * nominal[j]) * u(rng);
  }
}

enum class Hold { kFree, kHeldAtSteadyState, kHeldHere, kReleased };

/// The discrete part of a point: modes as the solver would hold them.
core::Discrete DiscreteOf(const core::Network& net, Hold hold, const Point& steady, const Point& here, bool left) {
  core::Discrete d;
  if (left) d.left_limit_at = here.t;
  switch (hold) {
    case Hold::kFree: break;
    case Hold::kHeldAtSteadyState: d.modes = net.InitialModes(here.t, steady.y.data(), steady.yp.data(), left); break;
    case Hold::kHeldHere: d.modes = net.InitialModes(here.t, here.y.data(), here.yp.data(), left); break;
    case Hold::kReleased: d.modes.assign(net.num_modes(), std::numeric_limits<double>::quiet_NaN()); break;
  }
  return d;
}

const char* HoldName(Hold h) {
  switch (h) {
    case Hold::kFree: return "free modes";
    case Hold::kHeldAtSteadyState: return "modes held from the steady state";
    case Hold::kHeldHere: return "modes held from this state";
    case Hold::kReleased: return "modes released (NaN)";
  }
  return "?";
}

/// The points of one netlist, in full variables: {steady, small and large perturbations}
/// x {t0, first breakpoint} x {left limit off, on} x the four ways of holding modes.
std::vector<Point> Points(const netlists::LoadedNetlist& net, const std::vector<double>& y0,
                          const std::vector<double>& yp0) {
  const core::Network& n = *net.network;
  struct Perturbation {
    double rel, abs;
    const char* name;
  };
  // Large: 30 % of each value and 3 nominals (3 mm of stroke, 0.3 of the spool's travel),
  // so that modes held from the steady state are continued beyond their guards.
  const std::vector<Perturbation> perturbations = {{0.0, 0.0, "steady state"},
                                                   {1e-4, 1e-3, "small perturbation"},
                                                   {1e-4, 1e-3, "small perturbation"},
                                                   {0.3, 3.0, "large perturbation"},
                                                   {0.3, 3.0, "large perturbation"},
                                                   {0.3, 3.0, "large perturbation"}};
  std::mt19937 rng(20240610);
  std::vector<Point> points;
  for (double t : Times(net)) {
    for (bool left : {false, true}) {
      Point steady{t, y0, yp0, {}, ""};
      for (size_t k = 0; k < perturbations.size(); ++k) {
        Point here = steady;
        Perturb(rng, perturbations[k].rel, perturbations[k].abs, n.nominal(), here);
        for (Hold hold : {Hold::kFree, Hold::kHeldAtSteadyState, Hold::kHeldHere, Hold::kReleased}) {
          Point p = here;
          p.discrete = DiscreteOf(n, hold, steady, here, left);
          std::ostringstream label;
          label << perturbations[k].name << " " << k << ", t = " << t << (left ? " (left limit)" : "") << ", "
                << HoldName(hold);
          p.label = label.str();
          points.push_back(std::move(p));
        }
      }
    }
  }
  return points;
}

Point Reduced(const core::ReducedDae& dae, const Point& full) {
  Point p = full;
  p.y.resize(dae.size());
  p.yp.resize(dae.size());
  dae.Reduce(full.y.data(), p.y.data());
  dae.Reduce(full.yp.data(), p.yp.data());
  return p;
}

/// Points whose held modes are continued beyond a guard (the guard negative), as the
/// solver does inside a step until it locates the root.
int PointsBeyondAGuard(const core::Network& net, const std::vector<Point>& points) {
  int beyond = 0;
  std::vector<double> g(net.num_modes());
  for (const Point& p : points) {
    if (p.discrete.modes.empty()) continue;
    net.Guards(p.t, p.y.data(), p.yp.data(), p.discrete, g.data());
    beyond += std::any_of(g.begin(), g.end(), [](double v) { return v < 0.0; }) ? 1 : 0;
  }
  return beyond;
}

/// The whole check on one netlist: the full network and, when `reduce`, the reduced DAE.
void CheckNetlist(const netlists::LoadedNetlist& net, bool reduce) {
  const core::Network& n = *net.network;
  std::vector<double> y0, yp0;
  solvers::InitialState(n, testing::OptionsOf(net), y0, yp0);
  ASSERT_GT(n.num_modes(), 0) << "the check is meant to cover held modes";
  ASSERT_EQ(Times(net).size(), 2u) << "the check is meant to cover the left limit at a breakpoint";
  const std::vector<Point> points = Points(net, y0, yp0);
  EXPECT_GT(PointsBeyondAGuard(n, points), 0) << "no point holds a mode beyond its guard";
  if (!reduce) {
    for (const Point& p : points) ExpectJacobianMatchesDifferences(n, p);
    return;
  }
  const core::ReducedDae dae(n, net.simulation.t0, y0, true);
  ASSERT_LT(dae.size(), n.size()) << "nothing was reduced";
  for (const Point& p : points) ExpectJacobianMatchesDifferences(dae, Reduced(dae, p));
}

// The stand of 2N = 8 caliper halves is one subcircuit instance with count 8: its
// through contributions into the brake node are weighted by 8.
TEST(NetworkJacobian, ReducedBrakeSystemCount8MatchesDifferences) {
  const auto net = LoadLibraryNetlist("reduced_brake_system.json");
  ASSERT_EQ(net.network->count(net.network->FindInstance("stand.chamber")), 8.0);
  CheckNetlist(net, false);
}

TEST(NetworkJacobian, ReducedBrakeSystemReducedDaeMatchesDifferences) {
  CheckNetlist(LoadLibraryNetlist("reduced_brake_system.json"), true);
}

// Another count (N = 1: 2 halves) with the reduction: a weight applied to the wrong
// slots would agree with the differences only by accident at one count.
TEST(NetworkJacobian, ReducedBrakeSystemCount2ReducedMatchesDifferences) {
  const auto net = LoadLibraryNetlist("reduced_brake_system.json", {{"N", "1"}});
  ASSERT_EQ(net.network->count(net.network->FindInstance("stand.chamber")), 2.0);
  CheckNetlist(net, true);
}

TEST(NetworkJacobian, BrakeChannelMatchesDifferences) { CheckNetlist(LoadLibraryNetlist("brake_channel.json"), false); }

TEST(NetworkJacobian, BrakeChannelReducedDaeMatchesDifferences) {
  CheckNetlist(LoadLibraryNetlist("brake_channel.json"), true);
}

/// The entry (row, col) of dF/dy' at y, y' = 0.
double DerivativeEntry(const core::Network& net, const std::vector<double>& y, int row, int col) {
  std::vector<double> yp(net.size(), 0.0), values(net.nnz());
  net.Jacobian(0.0, y.data(), yp.data(), 0.0, 1.0, values.data());
  for (auto k = net.col_ptr()[col]; k < net.col_ptr()[col + 1]; ++k) {
    if (net.row_index()[k] == row) return values[k];
  }
  return std::nan("");
}

// The differences check the Jacobian against the residual, which uses the same weights;
// this checks the weight itself: the chamber's displacement flow into the brake node,
// count A ds/dt, is 8 A for N = 4 and 2 A for N = 1 (A = 74.6 cm^2).
TEST(NetworkJacobian, CountWeightsTheStandsFlowIntoTheBrakeNode) {
  const auto four = LoadLibraryNetlist("reduced_brake_system.json");
  const auto one = LoadLibraryNetlist("reduced_brake_system.json", {{"N", "1"}});
  const core::Network& n4 = *four.network;
  const int row = n4.FindProbe("V0.a.p").index;  // a node's row has its variable's index
  const int col = n4.FindProbe("stand.shoe.flange.s").index;
  ASSERT_EQ(one.network->FindProbe("V0.a.p").index, row);
  ASSERT_EQ(one.network->FindProbe("stand.shoe.flange.s").index, col);
  std::vector<double> y(n4.size()), yp(n4.size());
  n4.Start(y.data(), yp.data());
  EXPECT_NEAR(std::abs(DerivativeEntry(n4, y, row, col)), 8.0 * 74.6e-4, 1e-12);
  EXPECT_NEAR(std::abs(DerivativeEntry(*one.network, y, row, col)), 2.0 * 74.6e-4, 1e-12);
}

}  // namespace
}  // namespace hydromech
