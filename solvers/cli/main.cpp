// hydromech: the netlist solver.
//   hydromech run NETLIST [-o OUT.csv] [--set NAME=VALUE]... [--output a,b,...]
//                 [--stats-json FILE] [--quiet] [simulation flags: solvers/simulation_options.hpp]
//   hydromech components [--json | --markdown]
// Exit codes: 0 success, 2 bad input, 3 solver failure, 1 internal error.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/catalog.hpp"
#include "netlists/loader.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/output_file.hpp"
#include "solvers/transient.hpp"

namespace hydromech::cli {

namespace {

std::string Usage() {
  return "usage:\n"
         "  hydromech run NETLIST [-o OUT.csv] [--set NAME=VALUE]... [--output a,b,...] [--stats-json FILE]\n"
         "                [--quiet] [SIMULATION FLAGS]\n"
         "  hydromech components [--json | --markdown]\n"
         "  hydromech linearize NETLIST --input NAME --output NAME [--at steady|T] [-o OUT.json] [--set ...]\n"
         "                [SIMULATION FLAGS]\n"
         "  hydromech freqresp NETLIST --input NAME --output NAME --f-min F --f-max F [--points N] -o bode.csv\n"
         "                [--frequencies F1,F2,...] [--plot bode.png] [--title T] [--at steady|T] [--set ...]\n"
         "                [SIMULATION FLAGS]\n"
         "simulation flags (over the netlist's \"simulation\" block; values in units, e.g. 250ms):\n" +
         solvers::SimulationFlagsHelp() + "exit codes: 0 success, 2 bad input, 3 solver failure\n";
}

void WriteStatsJson(const std::string& path, const std::string& netlist, const solvers::SolverStats& s) {
  const std::pair<const char*, double> fields[] = {
      {"unknowns", s.unknowns},
      {"nonzeros", static_cast<double>(s.nonzeros)},
      {"steps", static_cast<double>(s.steps)},
      {"residual_evals", static_cast<double>(s.residual_evals)},
      {"jacobian_evals", static_cast<double>(s.jacobian_evals)},
      {"klu_factorizations", static_cast<double>(s.factorizations)},
      {"nonlinear_iterations", static_cast<double>(s.nonlinear_iterations)},
      {"error_test_failures", static_cast<double>(s.error_test_failures)},
      {"convergence_failures", static_cast<double>(s.convergence_failures)},
      {"reinitialisations", static_cast<double>(s.reinitialisations)},
      {"events", static_cast<double>(s.events)},
      {"recoveries", static_cast<double>(s.recoveries)},
      {"releases", static_cast<double>(s.releases)},
      {"low_order_dwells", static_cast<double>(s.low_order_dwells)},
      {"steady_iterations", static_cast<double>(s.steady_iterations)},
      {"wall_seconds", s.wall_seconds},
  };
  solvers::AtomicFile js(path);
  std::fprintf(js.get(), "{\n  \"netlist\": %s", JsonString(netlist).c_str());
  for (const auto& [key, value] : fields) std::fprintf(js.get(), ",\n  \"%s\": %s", key, JsonNumber(value).c_str());
  std::fprintf(js.get(), "\n}\n");
  js.Commit();
}

/// The CSV's columns: the netlist's outputs, or the --output selection (aliases or variables).
struct Columns {
  std::vector<std::string> names;
  std::vector<core::Network::Probe> probes;
  std::vector<double> scales;
  void Add(const std::string& name, const core::Network::Probe& probe, double scale) {
    names.push_back(name);
    probes.push_back(probe);
    scales.push_back(scale);
  }
};

Columns SelectColumns(const netlists::LoadedNetlist& net, const std::string& selection) {
  Columns c;
  if (selection.empty()) {
    for (size_t i = 0; i < net.outputs.size(); ++i) c.Add(net.outputs[i].name, net.probes[i], net.outputs[i].scale);
    return c;
  }
  for (const std::string& want : SplitList(selection)) {
    const auto alias = std::find_if(net.outputs.begin(), net.outputs.end(), [&](const auto& o) { return o.name == want; });
    if (alias != net.outputs.end()) {
      const size_t i = static_cast<size_t>(alias - net.outputs.begin());
      c.Add(want, net.probes[i], alias->scale);
      continue;
    }
    try {
      c.Add(want, netlists::FindOutputProbe(*net.network, want), 1.0);
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--output: ") + e.what());
    }
  }
  return c;
}

int Run(const std::vector<std::string>& args) {
  const RunArguments a = ParseRunArguments(args);
  if (a.help) {
    std::fputs(Usage().c_str(), stdout);
    return 0;
  }
  netlists::LoadedNetlist net = netlists::LoadNetlistFile(a.netlist, a.overrides, DefaultRegistry());
  const solvers::SimulationOptions opt = WithFlags(net.simulation, a.settings);

  const Columns columns = SelectColumns(net, a.outputs);
  const std::vector<std::string>& names = columns.names;
  const std::vector<core::Network::Probe>& probes = columns.probes;
  const std::vector<double>& scales = columns.scales;

  const std::string out_path =
      a.output_file.empty() ? std::filesystem::path(a.netlist).stem().string() + ".csv" : a.output_file;
  solvers::AtomicFile csv(out_path);
  std::fprintf(csv.get(), "time");
  for (const std::string& n : names) std::fprintf(csv.get(), ",%s", n.c_str());
  std::fprintf(csv.get(), "\n");
  const core::Network& network = *net.network;
  const auto write = [&](double t, const double* y, const double* yp, const core::Discrete& d) {
    std::fprintf(csv.get(), "%.10g", t);
    for (size_t k = 0; k < probes.size(); ++k) {
      std::fprintf(csv.get(), ",%.12g", scales[k] * network.Evaluate(probes[k], t, y, yp, &d));
    }
    std::fprintf(csv.get(), "\n");
  };
  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  double last_shown = -1.0;
  const auto progress = [&](double t) {
    const int pct = static_cast<int>(100.0 * (t - opt.t0) / (opt.t_end - opt.t0));
    if (pct == last_shown) return;
    last_shown = pct;
    std::fprintf(stderr, "\r%s: t = %.4g s (%d %%)", net.name.c_str(), t, pct);
  };
  solvers::SolverStats stats;
  try {
    stats = solvers::Simulate(network, opt, write, tty ? solvers::ProgressFn(progress) : nullptr);
  } catch (...) {
    if (tty) std::fprintf(stderr, "\n");
    throw;
  }
  if (tty) std::fprintf(stderr, "\r\033[K");
  for (const std::string& w : stats.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  csv.Commit();
  if (!a.quiet) {
    std::fprintf(stderr,
                 "%s: t = %g..%g s, %d unknowns integrated (%d settled by the reduction), %ld nonzeros\n"
                 "  steps %ld, residual evaluations %ld, Jacobian evaluations %ld, KLU factorisations %ld,\n"
                 "  nonlinear iterations %ld, error-test failures %ld, convergence failures %ld, "
                 "re-initialisations %ld,\n  events %ld, recoveries %ld, releases after chattering %ld, low-order dwells %ld\n"
                 "  wall time %.4f s\nwrote %s\n",
                 net.name.c_str(), opt.t0, opt.t_end, stats.unknowns, stats.eliminated, stats.nonzeros, stats.steps,
                 stats.residual_evals, stats.jacobian_evals, stats.factorizations, stats.nonlinear_iterations,
                 stats.error_test_failures, stats.convergence_failures, stats.reinitialisations, stats.events,
                 stats.recoveries, stats.releases, stats.low_order_dwells, stats.wall_seconds, out_path.c_str());
  }
  if (!a.quiet && !stats.settled.empty()) {
    std::string list;
    for (const std::string& s : stats.settled) list += (list.empty() ? "" : ", ") + s;
    std::fprintf(stderr, "settled by the reduction: %s\n", list.c_str());
  }
  if (!a.stats_json.empty()) WriteStatsJson(a.stats_json, net.name, stats);
  return 0;
}

/// netlists/library of the source tree the binary was built in (build/bin/hydromech).
std::string LibraryDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const auto dir = exe.parent_path().parent_path().parent_path() / "netlists" / "library";
  return std::filesystem::is_directory(dir) ? dir.string() : "";
}

int Components(const std::vector<std::string>& args) {
  const std::string lib = LibraryDir();
  if (args.empty()) {
    std::cout << netlists::CatalogText(DefaultRegistry(), lib);
  } else if (args.size() == 1 && args[0] == "--json") {
    std::cout << netlists::CatalogJson(DefaultRegistry(), lib);
  } else if (args.size() == 1 && args[0] == "--markdown") {
    std::cout << netlists::CatalogMarkdown(DefaultRegistry(), lib);
  } else {
    throw core::InputError("components: unexpected argument " + args[0] + " (expected --json or --markdown)");
  }
  return 0;
}

}  // namespace

RunArguments ParseRunArguments(const std::vector<std::string>& args) {
  RunArguments a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw core::InputError(s + ": expects a value");
      return args[++i];
    };
    if (TakeSimulationFlag(args, i, a.settings)) {
      continue;
    } else if (s == "-h" || s == "--help") {
      a.help = true;
    } else if (s == "-o" || s == "--out") {
      a.output_file = value();
    } else if (s == "--set") {
      a.overrides.push_back(netlists::ParseOverride(value()));
    } else if (s == "--output") {
      a.outputs = value();
    } else if (s == "--stats-json") {
      a.stats_json = value();
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      throw core::InputError("unknown option " + s);
    } else if (a.netlist.empty()) {
      a.netlist = s;
    } else {
      throw core::InputError("unexpected argument " + s + " (one netlist per run)");
    }
  }
  if (a.netlist.empty() && !a.help) throw core::InputError("run: missing NETLIST");
  return a;
}

int Main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
      std::fputs(Usage().c_str(), args.empty() ? stderr : stdout);
      return args.empty() ? 2 : 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "run") return Run(rest);
    if (args[0] == "components") return Components(rest);
    if (args[0] == "linearize") return Linearize(rest);
    if (args[0] == "freqresp") return FrequencyResponse(rest);
    throw core::InputError("unknown command " + args[0] + "\n" + Usage());
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const core::SolverError& e) {
    std::fprintf(stderr, "solver failure: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace hydromech::cli

int main(int argc, char** argv) { return hydromech::cli::Main(argc, argv); }
