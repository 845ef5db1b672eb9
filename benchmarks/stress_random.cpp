// Robustness suite (issue 9, item 6): seeded random but physically sensible variations
// of the reduced brake system, the brake channel's emergency stop and the full caliper
// (benchmarks/stress/variations.cpp has the ranges). Prints one line per failure with
// its seed, the first line of the message and the `hydromech run ...` command that
// reproduces it (from the source tree's root), then a summary per scenario.
//   build/bin/stress_random [--scenario reduced|estop|full_caliper|all] [--runs N] [--seed S]
//                           [--jobs J] [--wall-limit SECONDS] [--no-reduce] [--verbose]
// Exit code 0 when every run ended without failure, 1 otherwise, 2 for bad arguments.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "benchmarks/stress/variations.hpp"

namespace hydromech::stress {
namespace {

constexpr const char* kUsage =
    "usage: stress_random [--scenario reduced|estop|full_caliper|all] [--runs N] [--seed S] [--jobs J]\n"
    "                     [--wall-limit SECONDS] [--no-reduce] [--verbose]\n";
constexpr int kDefaultRuns = 100;
constexpr double kDefaultWallLimit = 60.0;  // s per run
constexpr size_t kExampleSeeds = 8;         // seeds listed per message group

struct StressOptions {
  std::vector<std::string> scenarios = ScenarioNames();
  int runs = kDefaultRuns;
  std::uint64_t seed = 1;
  int jobs = 1;
  double wall_limit = kDefaultWallLimit;
  bool verbose = false;
  bool no_reduce = false;
};

StressOptions ParseArguments(int argc, char** argv) {
  StressOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + ": expects a value");
      return argv[++i];
    };
    if (a == "--scenario") {
      const std::string s = value();
      o.scenarios = s == "all" ? ScenarioNames() : std::vector<std::string>{s};
      Unavailable(o.scenarios.front(), ".");  // throws for an unknown name
    } else if (a == "--runs") {
      o.runs = std::stoi(value());
    } else if (a == "--seed") {
      o.seed = std::stoull(value());
    } else if (a == "--jobs") {
      o.jobs = std::max(1, std::stoi(value()));
    } else if (a == "--wall-limit") {
      o.wall_limit = std::stod(value());
    } else if (a == "--no-reduce") {
      o.no_reduce = true;
    } else if (a == "--verbose" || a == "-v") {
      o.verbose = true;
    } else {
      throw std::invalid_argument("unexpected argument " + a);
    }
  }
  if (o.runs < 0) throw std::invalid_argument("--runs: must not be negative");
  return o;
}

std::string FirstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// The first line of a message with its numbers blanked to '#' (not the digits inside a
/// name such as KIN_MXNEWT_5X_EXCEEDED), to group the failures of one kind.
std::string Pattern(const std::string& message) {
  const std::string line = FirstLine(message);
  std::string p;
  size_t i = 0;
  while (i < line.size()) {
    if (!IsDigit(line[i]) || (i > 0 && IsWordChar(line[i - 1]))) {
      p += line[i++];
      continue;
    }
    while (i < line.size() && (IsDigit(line[i]) || line[i] == '.')) ++i;
    if (i + 1 < line.size() && line[i] == 'e' && (IsDigit(line[i + 1]) || line[i + 1] == '-' || line[i + 1] == '+')) {
      for (i += 2; i < line.size() && IsDigit(line[i]);) ++i;
    }
    p += '#';
  }
  return p;
}

/// Runs the variations on `jobs` threads (one network each); results in seed order.
std::vector<RunResult> RunAll(const std::vector<Variation>& variations, const StressOptions& o,
                              const RunOptions& run) {
  std::vector<RunResult> results(variations.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t k = next++; k < variations.size(); k = next++) {
      results[k] = RunVariation(variations[k], run);
      if (!o.verbose) continue;
      const std::lock_guard<std::mutex> lock(print);
      std::printf("  %s seed %llu: %s, %.2f s, %ld steps\n", variations[k].scenario.c_str(),
                  static_cast<unsigned long long>(variations[k].seed), ExitKindName(results[k].kind),
                  results[k].wall_seconds, results[k].steps);
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < o.jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  return results;
}

void PrintFailures(const std::vector<Variation>& variations, const std::vector<RunResult>& results, bool verbose) {
  for (size_t k = 0; k < results.size(); ++k) {
    if (results[k].ok) continue;
    const std::string message = verbose ? results[k].message : FirstLine(results[k].message);
    std::printf("FAIL %s seed %llu (%s, %.2f s): %s\n    %s\n", variations[k].scenario.c_str(),
                static_cast<unsigned long long>(variations[k].seed), ExitKindName(results[k].kind),
                results[k].wall_seconds, message.c_str(), results[k].command.c_str());
  }
}

struct Tally {
  int runs = 0, ok = 0;
  int by_kind[kExitKinds] = {};
  double total_wall = 0.0, max_wall = 0.0;
  std::uint64_t slowest_seed = 0;
  std::map<std::string, std::vector<std::uint64_t>> by_message;  // pattern -> seeds
};

Tally Count(const std::vector<Variation>& variations, const std::vector<RunResult>& results) {
  Tally t;
  for (size_t k = 0; k < results.size(); ++k) {
    const RunResult& r = results[k];
    ++t.runs;
    t.ok += r.ok ? 1 : 0;
    ++t.by_kind[static_cast<int>(r.kind)];
    t.total_wall += r.wall_seconds;
    if (r.wall_seconds > t.max_wall) {
      t.max_wall = r.wall_seconds;
      t.slowest_seed = variations[k].seed;
    }
    if (!r.ok) t.by_message[Pattern(r.message)].push_back(variations[k].seed);
  }
  return t;
}

void PrintSummary(const std::string& scenario, const Tally& t, double elapsed) {
  std::printf("%s: %d runs, %d ok, %d failed", scenario.c_str(), t.runs, t.ok, t.runs - t.ok);
  for (int k = 1; k < kExitKinds; ++k) {
    if (t.by_kind[k] > 0) std::printf(", %s %d", ExitKindName(static_cast<ExitKind>(k)), t.by_kind[k]);
  }
  std::printf("; wall time %.1f s in all, max %.2f s (seed %llu), %.2f runs/s elapsed\n", t.total_wall, t.max_wall,
              static_cast<unsigned long long>(t.slowest_seed), elapsed > 0.0 ? t.runs / elapsed : 0.0);
  for (const auto& [pattern, seeds] : t.by_message) {
    std::printf("  %3zu x %s\n      seeds", seeds.size(), pattern.c_str());
    for (size_t k = 0; k < std::min(seeds.size(), kExampleSeeds); ++k) {
      std::printf(" %llu", static_cast<unsigned long long>(seeds[k]));
    }
    std::printf("%s\n", seeds.size() > kExampleSeeds ? " ..." : "");
  }
}

/// Runs one scenario; returns its tally (empty when the scenario is not available).
Tally RunScenario(const std::string& scenario, const StressOptions& o) {
  const RunOptions run{HYDROMECH_SOURCE_DIR, o.wall_limit};
  const std::string why = Unavailable(scenario, run.source_dir);
  if (!why.empty()) {
    std::printf("%s: skipped, %s\n", scenario.c_str(), why.c_str());
    return Tally{};
  }
  std::vector<Variation> variations;
  for (int k = 0; k < o.runs; ++k) {
    variations.push_back(DrawVariation(scenario, o.seed + k));
    variations.back().solver.no_reduce = o.no_reduce;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunResult> results = RunAll(variations, o, run);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintFailures(variations, results, o.verbose);
  const Tally t = Count(variations, results);
  PrintSummary(scenario, t, elapsed);
  std::fflush(stdout);
  return t;
}

int Main(int argc, char** argv) {
  StressOptions o;
  try {
    o = ParseArguments(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n%s", e.what(), kUsage);
    return 2;
  }
  std::printf("stress_random: %d runs per scenario, seeds %llu.., %d job(s), wall limit %g s per run; "
              "reproducers run from %s\n",
              o.runs, static_cast<unsigned long long>(o.seed), o.jobs, o.wall_limit, HYDROMECH_SOURCE_DIR);
  int passed = 0, failed = 0;
  for (const std::string& scenario : o.scenarios) {
    const Tally t = RunScenario(scenario, o);
    passed += t.ok;
    failed += t.runs - t.ok;
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace
}  // namespace hydromech::stress

int main(int argc, char** argv) { return hydromech::stress::Main(argc, argv); }
