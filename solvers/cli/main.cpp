// hydromech: the netlist solver.
//   hydromech run NETLIST [-o OUT.csv|.h5|.mat] [--set NAME=VALUE]... [--output a,b,...]
//                 [--stats-json FILE] [--quiet] [simulation flags: solvers/simulation_options.hpp]
//   hydromech components [--json | --markdown]
//   hydromech report NETLIST [run options] [--from RESULT.csv] [--check]   (docs/report.md)
// Exit codes: 0 success, 2 bad input, 3 solver failure, 4 a limit failed (--check), 1 internal error.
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
#include "netlists/result_columns.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/metrics.hpp"
#include "solvers/output_file.hpp"
#include "solvers/report.hpp"
#include "solvers/transient.hpp"

namespace hydromech::cli {

namespace {

std::string Usage() {
  return "usage:\n"
         "  hydromech run NETLIST [-o OUT.csv] [--set NAME=VALUE]... [--output a,b,...] [--stats-json FILE]\n"
         "                [--quiet] [SIMULATION FLAGS]\n"
         "                -o OUT.h5 / OUT.hdf5: HDF5, -o OUT.mat: MAT v5 [--mat-version 7.3] (docs/results.md)\n"
         "  hydromech report NETLIST [-o OUT.csv] [--from RESULT.csv] [--check] [--set NAME=VALUE]... [SIMULATION FLAGS]\n"
         "                (or run --report): the netlist's \"metrics\" checked against their limits ->\n"
         "                OUT.report.json, OUT.report.md, OUT.png; --from: of an earlier result, without simulating;\n"
         "                --check: exit code 4 when a limit fails\n"
         "  hydromech components [--json | --markdown]\n"
         "  hydromech linearize NETLIST --input NAME --output NAME [--at steady|T] [-o OUT.json] [--set ...]\n"
         "                [SIMULATION FLAGS]\n"
         "  hydromech freqresp NETLIST --input NAME --output NAME --f-min F --f-max F [--points N] -o bode.csv\n"
         "                [--frequencies F1,F2,...] [--plot bode.png] [--title T] [--at steady|T] [--set ...]\n"
         "                [SIMULATION FLAGS]\n"
         "simulation flags (over the netlist's \"simulation\" block; values in units, e.g. 250ms):\n" +
         solvers::SimulationFlagsHelp() + "exit codes: 0 success, 2 bad input, 3 solver failure, 4 a limit failed (report --check)\n";
}

void WriteStatsJson(const std::string& path, const std::string& netlist, const solvers::SolverStats& s) {
  solvers::AtomicFile js(path);
  std::fprintf(js.get(), "{\n  \"netlist\": %s", JsonString(netlist).c_str());
  for (const solvers::StatField& f : solvers::StatFields(s)) {
    std::fprintf(js.get(), ",\n  \"%s\": %s", f.name, JsonNumber(f.value).c_str());
  }
  std::fprintf(js.get(), "\n}\n");
  js.Commit();
}

std::string StatsLine(const solvers::SolverStats& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d unknowns, %ld steps, %ld events, %ld recoveries, wall time %.3f s", s.unknowns,
                s.steps, s.events, s.recoveries, s.wall_seconds);
  return buf;
}

void PrintStats(const netlists::LoadedNetlist& net, const solvers::SimulationOptions& opt,
                const solvers::SolverStats& stats, const std::string& out_path) {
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
  if (!stats.settled.empty()) {
    std::string list;
    for (const std::string& s : stats.settled) list += (list.empty() ? "" : ", ") + s;
    std::fprintf(stderr, "settled by the reduction: %s\n", list.c_str());
  }
}

/// Simulates into the result file at out_path (solvers/results: written only when the run
/// succeeds); keeps the columns in `keep` when given (for the report).
solvers::SolverStats SimulateToResult(const RunArguments& a, const netlists::LoadedNetlist& net,
                                      const solvers::SimulationOptions& opt, const netlists::ResultColumns& columns,
                                      const std::string& out_path, solvers::Series* keep) {
  const std::unique_ptr<solvers::ResultWriter> result = OpenResult(a, out_path, columns);
  if (keep) {
    keep->names = columns.names;
    keep->units = columns.units;
    keep->columns.assign(columns.names.size(), {});
  }
  const core::Network& network = *net.network;
  std::vector<double> row(columns.probes.size());
  const auto write = [&](double t, const double* y, const double* yp, const core::Discrete& d) {
    for (size_t k = 0; k < row.size(); ++k) row[k] = columns.scales[k] * network.Evaluate(columns.probes[k], t, y, yp, &d);
    result->Row(t, row.data());
    if (!keep) return;
    keep->t.push_back(t);
    for (size_t k = 0; k < row.size(); ++k) keep->columns[k].push_back(row[k]);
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
  result->Commit(RunMetadataOf(a, net, stats));
  return stats;
}

/// The metrics of a run, printed and written as <stem>.report.{json,md} + <stem>.png.
int Report(const RunArguments& a, const netlists::LoadedNetlist& net, const solvers::Series& series,
           const std::string& csv_path, const std::string& solver_line) {
  solvers::ReportInput in;
  in.netlist = a.netlist;
  in.name = net.name;
  in.description = net.description;
  for (const netlists::Override& o : a.overrides) in.overrides.push_back(o.name + "=" + o.value);
  in.csv = csv_path;
  in.csv_result = !a.from_csv.empty() || solvers::ResultFormatOf(csv_path, "-o") == solvers::ResultFormat::kCsv;
  in.series = &series;
  in.spec = &net.report;
  in.parameters = &net.parameters;
  in.metrics = solvers::EvaluateMetrics(net.metrics, series, net.parameters);
  in.solver_summary = solver_line;
  const std::filesystem::path p(csv_path);
  const std::string stem = (p.parent_path() / p.stem()).string();
  const std::vector<std::string> written = solvers::WriteReport(in, stem);
  std::fprintf(stdout, "%s%s%s\n%s", net.name.c_str(), net.description.empty() ? "" : ": ", net.description.c_str(),
               solvers::MetricsTable(in.metrics).c_str());
  for (const std::string& w : written) std::fprintf(stderr, "wrote %s\n", w.c_str());
  return a.check && !solvers::AllLimitsMet(in.metrics) ? 4 : 0;
}

int Run(const std::vector<std::string>& args, bool report_command) {
  RunArguments a = ParseRunArguments(args);
  a.report |= report_command;
  if (a.help) {
    std::fputs(Usage().c_str(), stdout);
    return 0;
  }
  if (!a.from_csv.empty() && !a.report) throw core::InputError("--from: only with hydromech report or run --report");
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(a.netlist, a.overrides, DefaultRegistry());
  const solvers::SimulationOptions opt = WithFlags(net.simulation, a.settings);
  const netlists::ResultColumns columns = netlists::SelectColumns(net, a.outputs);
  if (a.report) {
    if (net.metrics.empty()) throw core::InputError(a.netlist + ": no \"metrics\" to report (docs/report.md)");
    solvers::CheckMetrics(net.metrics, columns.names, net.parameters, opt.t0, opt.t_end);
    solvers::CheckReport(net.report, columns.names, net.parameters);
  }
  if (!a.from_csv.empty()) return Report(a, net, solvers::ReadCsv(a.from_csv), a.from_csv, "from an earlier run");
  const std::string out_path =
      a.output_file.empty() ? std::filesystem::path(a.netlist).stem().string() + ".csv" : a.output_file;
  solvers::Series series;
  const solvers::SolverStats stats = SimulateToResult(a, net, opt, columns, out_path, a.report ? &series : nullptr);
  if (!a.quiet) PrintStats(net, opt, stats, out_path);
  if (!a.stats_json.empty()) WriteStatsJson(a.stats_json, net.name, stats);
  return a.report ? Report(a, net, series, out_path, StatsLine(stats)) : 0;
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
    } else if (s == "--report") {
      a.report = true;
    } else if (s == "--check") {
      a.check = true;
    } else if (s == "--from") {
      a.from_csv = value();
    } else if (s == "--mat-version") {
      a.mat_version = value();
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
    if (args[0] == "run") return Run(rest, false);
    if (args[0] == "report") return Run(rest, true);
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
