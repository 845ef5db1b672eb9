// The whole plant against real time (issue 11: "at least 100x faster than real time on one
// core at its default tolerances"): the lowering emergency stop of netlists/plant/
// mine_hoist.json with elastic and with rigid ropes, and the single brake channel's stop
// for scale. Reports the simulated seconds per wall second ("x_real_time") and the steps.
//   build/bin/bench_plant [--benchmark_min_time=1]
#include <benchmark/benchmark.h>

#include <string>

#include "components/register.hpp"
#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace {

void BM_Netlist(benchmark::State& state, const std::string& file) {
  const auto net = hydromech::netlists::LoadNetlistFile(std::string(HYDROMECH_SOURCE_DIR) + "/" + file, {},
                                                        hydromech::DefaultRegistry());
  const hydromech::solvers::OutputFn none = [](double, const double*, const double*, const hydromech::core::Discrete&) {};
  hydromech::solvers::SolverStats stats;
  for (auto _ : state) stats = hydromech::solvers::Simulate(*net.network, net.simulation, none);
  const double span = net.simulation.t_end - net.simulation.t0;
  state.counters["x_real_time"] = benchmark::Counter(span * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["events"] = static_cast<double>(stats.events);
  state.counters["unknowns"] = stats.unknowns;
}

BENCHMARK_CAPTURE(BM_Netlist, mine_hoist, std::string("netlists/plant/mine_hoist.json"))->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Netlist, mine_hoist_rigid, std::string("netlists/plant/mine_hoist_rigid.json"))
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_Netlist, brake_channel_estop, std::string("examples/brake_channel_estop.json"))
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
