// Work-precision benchmark of scenario 1 of the reduced brake system: the
// netlist (framework: IDA + KLU, AD Jacobian) against the hand-written
// reference (CVODE, dense, hand-derived Jacobian) at rtol 1e-4, 1e-6, 1e-8.
// Prints, per tolerance, steps, Jacobian evaluations, the error against the
// reference at rtol 1e-12 (the exact solution to about 1e-6 bar), the time ratio at
// the same rtol and the ratio at equal error: the netlist's time over the reference's
// interpolated at the netlist's error on its work-precision curve (rtol 1e-4 .. 1e-10).
//   build/bin/bench_reduced_brake [--benchmark_min_time=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>
#include <limits>
#include <map>

#include "benchmarks/reference/reduced_brake_reference.hpp"
#include "benchmarks/reference/scenario1.hpp"
#include "components/register.hpp"
#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace hydromech {
namespace {

constexpr double kOutputInterval = 0.01;
const double kTolerances[] = {1e-4, 1e-6, 1e-8};

struct Run {
  std::vector<double> p, x;
  long steps = 0, jacobians = 0;
};

netlists::LoadedNetlist Load(const std::string& points) {
  return netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json",
                                   {{"u.points", points}, {"u.interpolation", "\"hold\""}}, DefaultRegistry());
}

const netlists::LoadedNetlist& Netlist() {
  static const netlists::LoadedNetlist net = Load(reference::Scenario1PointsJson());
  return net;
}

// Scenario 1 with its current steps k ms later, k = 0..kShifts-1. One trajectory's cost at
// rtol 1e-4 hangs on how long the integrator follows the ringing of the undamped rear stop
// after the impact (docs/performance.md): it moves by a factor of 10 between shifts of 1 ms.
// The ensemble's mean is the firm measure.
constexpr int kShifts = 16;
const std::vector<netlists::LoadedNetlist>& Shifted() {
  static const std::vector<netlists::LoadedNetlist> nets = [] {
    std::vector<netlists::LoadedNetlist> v;
    for (int k = 0; k < kShifts; ++k) {
      v.push_back(Load(reference::Scenario1PointsJson(1e-3 * k)));
    }
    return v;
  }();
  return nets;
}

Run RunNetlist(double rtol, bool reduce = false, const netlists::LoadedNetlist& net = Netlist(),
               std::optional<double> low_order_after_events = std::nullopt, double atol = 0.0) {
  size_t ip = 0, ix = 0;
  for (size_t k = 0; k < net.outputs.size(); ++k) {
    if (net.outputs[k].name == "p_brake") ip = k;
    if (net.outputs[k].name == "x_piston") ix = k;
  }
  solvers::SimulationOptions opt;
  opt.t_end = reference::kScenario1End;
  opt.rtol = rtol;
  opt.atol = atol > 0.0 ? atol : rtol;
  opt.output_interval = kOutputInterval;
  opt.reduce = reduce;
  if (low_order_after_events) opt.low_order_after_events = *low_order_after_events;
  Run run;
  const auto sink = [&](double t, const double* y, const double* yp, const core::Discrete& d) {
    run.p.push_back(net.outputs[ip].scale * net.network->Evaluate(net.probes[ip], t, y, yp, &d));
    run.x.push_back(net.outputs[ix].scale * net.network->Evaluate(net.probes[ix], t, y, yp, &d));
  };
  const solvers::SolverStats s = solvers::Simulate(*net.network, opt, sink);
  run.steps = s.steps;
  run.jacobians = s.jacobian_evals;
  return run;
}

Run RunReference(double rtol) {
  const reference::ReferenceResult r = reference::SimulateReference(
      reference::ReferenceParameters{}, reference::kScenario1Input, reference::kScenario1End, kOutputInterval, rtol);
  return Run{r.p, r.x, r.steps, r.jac_evals};
}

const Run& Tight() {
  static const Run tight = RunReference(1e-12);
  return tight;
}

double MaxError(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

template <bool kNetlist>
void BM_Scenario1(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  Run run;
  for (auto _ : state) run = kNetlist ? RunNetlist(rtol) : RunReference(rtol);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["jacobians"] = static_cast<double>(run.jacobians);
  state.counters["err_p_bar"] = MaxError(run.p, Tight().p) * 1e-5;
  state.counters["err_x_um"] = MaxError(run.x, Tight().x) * 1e6;
}

BENCHMARK_TEMPLATE(BM_Scenario1, true)->Name("netlist")->DenseRange(4, 8, 2)->Unit(benchmark::kMillisecond);

// Mean time and steps per run over the shifted scenarios (4 of them at 1e-8); range(1): the
// variant, kShiftedVariants[range(1)].
const char* const kShiftedVariants[] = {"defaults", "no low-order dwell", "reduced"};
void BM_Shifted(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  // 1: low_order_after_events = 0 (docs/events.md step 8); 2: "reduce": true.
  const std::optional<double> dwell = state.range(1) == 1 ? std::optional<double>(0.0) : std::nullopt;
  const bool reduce = state.range(1) == 2;
  const int n = state.range(0) >= 8 ? 4 : kShifts;
  double steps = 0.0, most = 0.0;
  for (auto _ : state) {
    steps = most = 0.0;
    for (int k = 0; k < n; ++k) {
      const double s = static_cast<double>(RunNetlist(rtol, reduce, Shifted()[k], dwell).steps);
      steps += s / n;
      most = std::max(most, s);
    }
  }
  state.counters["mean_steps"] = steps;
  state.counters["max_steps"] = most;
  state.counters["runs"] = n;
}
BENCHMARK(BM_Shifted)->Name("netlist_shifted")->ArgsProduct({{4, 6, 8}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

// The optional reduction (8 integrated unknowns instead of 17).
void BM_Scenario1Reduced(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  Run run;
  for (auto _ : state) run = RunNetlist(rtol, true);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["jacobians"] = static_cast<double>(run.jacobians);
  state.counters["err_p_bar"] = MaxError(run.p, Tight().p) * 1e-5;
  state.counters["err_x_um"] = MaxError(run.x, Tight().x) * 1e6;
}
BENCHMARK(BM_Scenario1Reduced)->Name("netlist_reduced")->DenseRange(4, 8, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Scenario1, false)->Name("reference")->DenseRange(4, 10, 1)->Unit(benchmark::kMillisecond);

// The netlist asked for 1e-5 bar: rtol 1e-11 with atol 1e-13 (times each nominal; the
// pressure's is 1 bar): its error is the distance from the exact solution, the two models
// being the same equations. With the reduction, as a user's run.
void BM_Scenario1Tight(benchmark::State& state) {
  Run run;
  for (auto _ : state) run = RunNetlist(1e-11, true, Netlist(), std::nullopt, 1e-13);
  state.counters["steps"] = static_cast<double>(run.steps);
  state.counters["err_p_bar"] = MaxError(run.p, Tight().p) * 1e-5;
  state.counters["err_x_um"] = MaxError(run.x, Tight().x) * 1e6;
}
BENCHMARK(BM_Scenario1Tight)->Name("netlist_tight")->Iterations(1)->Unit(benchmark::kMillisecond);

/// Keeps each run's time and counters to print the work-precision table at the end.
class TableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      rows_[r.benchmark_name()] = {r.GetAdjustedRealTime(), r.counters};
    }
  }
  void PrintTable() const {
    PrintWorkPrecision();
    PrintShifted();
  }

 private:
  struct Row {
    double time;
    benchmark::UserCounters counters;
  };
  using Rows = std::map<std::string, Row>;
  static double Counter(const Rows::value_type& row, const char* k) {
    return static_cast<double>(row.second.counters.at(k));
  }

  // The reference's time at error `err` on its work-precision curve (rtol 1e-4 .. 1e-10):
  // the runs that no other run beats in both error and time (a tighter rtol may give a
  // larger error on this ringing system: 1e-7 against 1e-6), interpolated in log-log
  // between the two whose errors bracket `err`, extrapolated from the nearest two beyond
  // the curve's ends (`*extrapolated` set).
  double ReferenceTimeAt(double err, bool* extrapolated) const {
    std::vector<std::pair<double, double>> curve;  // (log err, log ms), by error
    for (int e = 4; e <= 10; ++e) {
      const auto r = rows_.find("reference/" + std::to_string(e));
      if (r != rows_.end()) curve.emplace_back(std::log(Counter(*r, "err_p_bar")), std::log(r->second.time));
    }
    std::sort(curve.begin(), curve.end());
    std::vector<std::pair<double, double>> front;  // by error, each cheaper than all before
    for (const auto& point : curve) {
      if (front.empty() || point.second < front.back().second) front.push_back(point);
    }
    curve.swap(front);
    *extrapolated = false;
    if (curve.size() < 2) return std::nan("");
    const double le = std::log(err);
    const auto along = [&](size_t k) {  // on the line through points k, k+1
      const auto& [e0, t0] = curve[k];
      const auto& [e1, t1] = curve[k + 1];
      return std::exp(e1 == e0 ? std::min(t0, t1) : t0 + (le - e0) * (t1 - t0) / (e1 - e0));
    };
    for (size_t k = 0; k + 1 < curve.size(); ++k) {
      if (curve[k].first <= le && le <= curve[k + 1].first) return along(k);
    }
    *extrapolated = true;
    return along(le < curve.front().first ? 0 : curve.size() - 2);
  }

  void PrintWorkPrecision() const {
    std::printf("\nwork-precision, scenario 1 (t = 0..%g s; errors against the reference at rtol 1e-12):\n",
                reference::kScenario1End);
    std::printf("%-6s | %12s %9s %6s %10s %9s | %12s %9s %10s | %6s | %14s %8s\n", "rtol", "netlist ms", "steps",
                "jac", "err p bar", "err x um", "reference ms", "steps", "err p bar", "ratio", "ref ms at err",
                "ratio");
    for (const char* kind : {"netlist", "netlist_reduced"}) {
      std::printf("%s:\n", std::string(kind) == "netlist" ? "netlist, the whole network (--no-reduce)"
                                                          : "netlist_reduced (the default)");
      for (int e = 4; e <= 8; e += 2) {
        const auto n = rows_.find(std::string(kind) + "/" + std::to_string(e));
        const auto r = rows_.find("reference/" + std::to_string(e));
        if (n == rows_.end() || r == rows_.end()) continue;
        bool extrapolated = false;
        const double equal = ReferenceTimeAt(Counter(*n, "err_p_bar"), &extrapolated);
        std::printf("1e-%-3d | %12.1f %9.0f %6.0f %10.4f %9.3f | %12.1f %9.0f %10.4f | %6.2f | %13.1f%s %8.2f\n", e,
                    n->second.time, Counter(*n, "steps"), Counter(*n, "jacobians"), Counter(*n, "err_p_bar"),
                    Counter(*n, "err_x_um"), r->second.time, Counter(*r, "steps"), Counter(*r, "err_p_bar"),
                    n->second.time / r->second.time, equal, extrapolated ? "*" : " ", n->second.time / equal);
      }
    }
    std::printf("(ratio at equal error: the netlist's time over the reference's at the netlist's error; "
                "* extrapolated)\nreference curve:\n");
    for (int e = 4; e <= 10; ++e) {
      const auto r = rows_.find("reference/" + std::to_string(e));
      if (r == rows_.end()) continue;
      std::printf("1e-%-3d | %12.1f ms %9.0f steps %10.6f bar\n", e, r->second.time, Counter(*r, "steps"),
                  Counter(*r, "err_p_bar"));
    }
    const auto t = rows_.lower_bound("netlist_tight");  // named with its iteration count
    if (t != rows_.end() && t->first.rfind("netlist_tight", 0) == 0) {
      std::printf("asked for 1e-5 bar (rtol 1e-11, atol 1e-13): %.1f ms, %.0f steps, error %.2g bar\n",
                  t->second.time, Counter(*t, "steps"), Counter(*t, "err_p_bar"));
    }
  }

  void PrintShifted() const {
    std::printf("\nscenario 1 with its steps shifted by 0, 1, 2, ... ms: mean per run\n");
    std::printf("%-6s %-22s | %12s %11s %11s %5s\n", "rtol", "variant", "ms per run", "mean steps", "max steps",
                "runs");
    for (int e = 4; e <= 8; e += 2) {
      for (int variant = 0; variant < 3; ++variant) {
        const auto n = rows_.find("netlist_shifted/" + std::to_string(e) + "/" + std::to_string(variant));
        if (n == rows_.end()) continue;
        std::printf("1e-%-3d %-22s | %12.1f %11.0f %11.0f %5.0f\n", e, kShiftedVariants[variant],
                    n->second.time / Counter(*n, "runs"), Counter(*n, "mean_steps"), Counter(*n, "max_steps"),
                    Counter(*n, "runs"));
      }
    }
  }

  Rows rows_;
};

}  // namespace
}  // namespace hydromech

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  hydromech::TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintTable();
  benchmark::Shutdown();
  return 0;
}
