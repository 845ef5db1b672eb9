// Scale (issue 12): a chain of n (hydraulic.LaminarRestriction + hydraulic.Volume) pairs fed
// by a 100 bar pressure step (n + 2 unknowns, 0.2 s, output every 10 ms), written to a JSON
// file, loaded from it and simulated as `hydromech run` does, at n = 1e3, 1e4, 1e5. Each size runs in a
// child process of its own, so that its peak memory (ru_maxrss) is its own.
//
//   build/bin/bench_scale [--sizes 1000,10000,100000] [--repeat R]
//
// Per size: the load (parse, flatten, connect, build the network with its structural
// checks), the solver's set-up to a consistent state at t0 (the time to the first output),
// the integration, the set-up's share of the total, the total time per unknown and step,
// the peak resident memory after loading and over the run, and that per unknown. With
// --repeat R each size runs R times, each in a process of its own (read the fastest: the
// machine's load moves the times; memory and steps do not change).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string ChainNetlist(int n) {
  std::string s;
  s.reserve(static_cast<size_t>(n) * 200 + 1000);
  s += R"({"name": "chain", "fluids": {"oil": {"rho": "876 kg/m^3", "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},)";
  s += R"( "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}})";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    s += ", \"r" + k + R"(": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-9}})";
    s += ", \"v" + k + R"(": {"type": "hydraulic.Volume", "params": {"V": "0.1 L", "p0": "0 bar"}})";
  }
  s += R"(}, "connections": [["src.a", "r0.a"])";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    s += ", [\"r" + k + ".b\", \"v" + k + ".a\"";
    if (i + 1 < n) s += ", \"r" + std::to_string(i + 1) + ".a\"";
    s += "]";
  }
  s += R"(], "simulation": {"t_end": "0.2 s", "output_interval": "10 ms", "init": "given"},)";
  s += " \"outputs\": [{\"name\": \"p_last\", \"var\": \"v" + std::to_string(n - 1) + ".a.p\"}]}";
  return s;
}

double PeakMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

struct Row {
  double load = 0, solver_setup = 0, integrate = 0, p_end = 0, peak_after_load = 0;
  long steps = 0;
  int unknowns = 0;
};

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// One load and run: the output callback records the first output's time (the solver's
// set-up ends there) and the probe's values, as a result writer would.
Row RunOnce(const std::string& file) {
  Row row;
  const auto t0 = Clock::now();
  const auto net = hydromech::netlists::LoadNetlistFile(file, {}, hydromech::DefaultRegistry());
  const auto t1 = Clock::now();
  row.peak_after_load = PeakMegabytes();
  Clock::time_point first{};
  std::vector<double> column;
  const auto output = [&](double t, const double* y, const double* yp, const hydromech::core::Discrete& d) {
    if (column.empty()) first = Clock::now();
    column.push_back(net.network->Evaluate(net.probes[0], t, y, yp, &d));
  };
  const auto stats = hydromech::solvers::Simulate(*net.network, net.simulation, output);
  const auto t2 = Clock::now();
  row.load = Seconds(t0, t1);
  row.solver_setup = Seconds(t1, first);
  row.integrate = Seconds(first, t2);
  row.steps = stats.steps;
  row.unknowns = stats.unknowns;
  row.p_end = column.back();
  return row;
}

// In a child process of its own (its peak memory is this run's): one row.
void MeasureSize(int n) {
  const std::string file = std::filesystem::temp_directory_path() / ("bench_scale_" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << ChainNetlist(n);
  const Row row = RunOnce(file);
  std::filesystem::remove(file);
  const double peak_mb = PeakMegabytes();
  const double total = row.load + row.solver_setup + row.integrate;
  const double setup = row.load + row.solver_setup;
  const double unknown_steps = static_cast<double>(row.unknowns) * row.steps;
  std::printf("| %d | %d | %ld | %.3f | %.3f | %.3f | %.3f | %.0f %% | %.0f | %.0f | %.2f | %.2f | %.3f |\n", n,
              row.unknowns, row.steps, row.load, row.solver_setup, row.integrate, total, 100.0 * setup / total,
              1e9 * total / unknown_steps, 1e9 * row.integrate / unknown_steps, row.peak_after_load, peak_mb,
              1024.0 * peak_mb / row.unknowns);
  std::fflush(stdout);
}

std::vector<int> ParseSizes(const std::string& arg) {
  std::vector<int> sizes;
  std::stringstream in(arg);
  for (std::string item; std::getline(in, item, ',');) sizes.push_back(std::max(1, std::atoi(item.c_str())));
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{1000, 10000, 100000};
  int repeat = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--sizes") sizes = ParseSizes(argv[i + 1]);
    else if (flag == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    else return std::fprintf(stderr, "usage: bench_scale [--sizes 1000,10000,100000] [--repeat R]\n"), 2;
  }
  std::printf("| n | unknowns | steps | load s | solver set-up s | integrate s | total s | set-up share | "
              "ns per unknown and step | integrate ns per unknown and step | peak MB after load | peak MB | KB per unknown |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (int n : sizes) {
    for (int r = 0; r < repeat; ++r) {
      const pid_t pid = fork();
      if (pid == 0) {
        MeasureSize(n);
        std::_Exit(0);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::fprintf(stderr, "bench_scale: n = %d failed\n", n), 1;
    }
  }
  return 0;
}
