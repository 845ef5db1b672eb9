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
#include "solvers/cli/options.hpp"
#include "core/suggest.hpp"
#include "solvers/metrics.hpp"
#include "solvers/modal_metrics.hpp"
#include "solvers/output_file.hpp"
#include "solvers/report.hpp"
#include "solvers/transient.hpp"

namespace hydromech::cli {

const CommandSpec<RunArguments>& RunSpec(bool report);

namespace {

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
               "re-initialisations %ld,\n  events %ld, recoveries %ld, releases after chattering %ld, low-order dwells %ld,\n  exact-Newton initialisations %ld\n"
               "  wall time %.4f s\nwrote %s\n",
               net.name.c_str(), opt.t0, opt.t_end, stats.unknowns, stats.eliminated, stats.nonzeros, stats.steps,
               stats.residual_evals, stats.jacobian_evals, stats.factorizations, stats.nonlinear_iterations,
               stats.error_test_failures, stats.convergence_failures, stats.reinitialisations, stats.events,
               stats.recoveries, stats.releases, stats.low_order_dwells, stats.exact_newton_inits, stats.wall_seconds,
               out_path.c_str());
  if (!stats.settled.empty()) {
    std::string list;
    for (const std::string& s : stats.settled) list += (list.empty() ? "" : ", ") + s;
    std::fprintf(stderr, "settled by the reduction: %s\n", list.c_str());
  }
}

/// Simulates into the result file at out_path (solvers/results: written only when the run
/// succeeds); keeps the columns in `keep` when given (for the report), and the states at the
/// resonance metrics' times in `states`.
solvers::SolverStats SimulateToResult(const RunArguments& a, const netlists::LoadedNetlist& net,
                                      const solvers::SimulationOptions& opt, const netlists::ResultColumns& columns,
                                      const std::string& out_path, solvers::Series* keep, solvers::RunStates* states) {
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
    if (states) states->Offer(t, y, yp, network.size());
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

/// The metrics of a run, printed and written as <stem>.report.{json,md} + <stem>.png; a
/// resonance linearises the network at its operating point: a state the run kept in `states`,
/// else simulated with the run's options.
int Report(const RunArguments& a, const netlists::LoadedNetlist& net, const solvers::SimulationOptions& opt,
           const solvers::Series& series, const std::string& csv_path, const std::string& solver_line,
           const solvers::RunStates* states) {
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
  in.metrics = solvers::EvaluateMetrics(net.metrics, series, net.parameters, solvers::PolesAtFn(*net.network, opt, states));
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
  RunArguments a = ParseRunArguments(args, report_command);
  a.report |= report_command;
  if (a.help) {
    std::fputs(CommandHelp(RunSpec(report_command)).c_str(), stdout);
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
  if (!a.from_csv.empty()) return Report(a, net, opt, solvers::ReadCsv(a.from_csv), a.from_csv, "from an earlier run", nullptr);
  const std::string out_path =
      a.output_file.empty() ? std::filesystem::path(a.netlist).stem().string() + ".csv" : a.output_file;
  solvers::Series series;
  solvers::RunStates states(solvers::ResonanceTimes(net.metrics, net.parameters, opt.t0, opt.t_end));
  const solvers::SolverStats stats =
      SimulateToResult(a, net, opt, columns, out_path, a.report ? &series : nullptr, a.report ? &states : nullptr);
  if (!a.quiet) PrintStats(net, opt, stats, out_path);
  if (!a.stats_json.empty()) WriteStatsJson(a.stats_json, net.name, stats);
  return a.report ? Report(a, net, opt, series, out_path, StatsLine(stats), &states) : 0;
}

int Components(const std::vector<std::string>& args) {
  const std::string lib = LibraryDir();
  if (args.empty()) {
    std::cout << netlists::CatalogText(DefaultRegistry(), lib);
  } else if (args.size() == 1 && args[0] == "--json") {
    std::cout << netlists::CatalogJson(DefaultRegistry(), lib);
  } else if (args.size() == 1 && args[0] == "--markdown") {
    std::cout << netlists::CatalogMarkdown(DefaultRegistry(), lib);
  } else if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << "usage: hydromech components [--json | --markdown]\n  every component type and library subcircuit: "
                 "ports, parameters (SI units, defaults, bounds), docs\n";
  } else {
    throw core::InputError("components: unexpected argument " + args[0] + " (expected --json or --markdown)");
  }
  return 0;
}

}  // namespace

const CommandSpec<RunArguments>& RunSpec(bool report) {
  using A = RunArguments;
  static const std::vector<CliOption<A>> options = {
      {{"-o", "--out"}, "FILE", "the result file: .csv (default NETLIST's name .csv), .h5/.hdf5 or .mat (docs/results.md)", [](A& a, const std::string& v) { a.output_file = v; }},
      {{"--set"}, "NAME=VALUE", "a netlist parameter (PS=150bar) or a component's (valve.x0=0.1mm); repeatable",
       [](A& a, const std::string& v) { a.overrides.push_back(netlists::ParseOverride(v)); }},
      {{"--output"}, "A,B:UNIT,...", "the columns: output aliases or probes (hydromech vars), each NAME or NAME:UNIT",
       [](A& a, const std::string& v) {
         if (v.empty()) throw core::InputError("--output: empty (name the columns, or leave --output out)");
         a.outputs = v;
       }},
      {{"--stats-json"}, "FILE", "the solver statistics as JSON", [](A& a, const std::string& v) { a.stats_json = v; }},
      {{"--report"}, "", "also the report of the netlist's \"metrics\" (docs/report.md)", [](A& a, const std::string&) { a.report = true; }},
      {{"--check"}, "", "with the report: exit code 4 when a limit fails", [](A& a, const std::string&) { a.check = true; }},
      {{"--from"}, "RESULT.csv", "the report of an earlier result, without simulating", [](A& a, const std::string& v) { a.from_csv = v; }},
      {{"--mat-version"}, "5|7.3", "with -o OUT.mat: MAT v5 (default) or v7.3 (HDF5-based; docs/results.md)",
       [](A& a, const std::string& v) { a.mat_version = v; }},
      {{"-q", "--quiet"}, "", "no progress and no statistics on stderr", [](A& a, const std::string&) { a.quiet = true; }},
  };
  static const CommandSpec<A> run{"run", "NETLIST [options]", "simulates the netlist and writes its outputs (CSV: name [unit] header)",
                                  options, true, ""};
  static const CommandSpec<A> rep{"report", "NETLIST [options]",
                                  "the netlist's \"metrics\" checked against their limits -> OUT.report.json, OUT.report.md, OUT.png",
                                  options, true, ""};
  return report ? rep : run;
}

RunArguments ParseRunArguments(const std::vector<std::string>& args, bool report) {
  RunArguments a;
  std::vector<std::string> positionals;
  const CommandSpec<RunArguments>& spec = RunSpec(report);
  a.help = !ParseCommand(spec, args, a, positionals, &a.settings);
  if (a.help) return a;
  if (positionals.empty()) throw core::InputError(spec.name + ": missing NETLIST (hydromech " + spec.name + " --help)");
  if (positionals.size() > 1) throw core::InputError("unexpected argument " + positionals[1] + " (one netlist per run)");
  a.netlist = positionals[0];
  return a;
}

/// The commands, in the order `hydromech --help` lists them.
struct Command {
  const char* name;
  const char* synopsis;
  int (*run)(const std::vector<std::string>&);
};

int RunCommand(const std::vector<std::string>& args) { return Run(args, false); }
int ReportCommand(const std::vector<std::string>& args) { return Run(args, true); }
int SchemaCommand(const std::vector<std::string>& args) { return Schema(args, LibraryDir()); }

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"run", "NETLIST [-o OUT.csv|.h5|.mat] [--set NAME=VALUE]... [--output a,b:bar,...] [SIMULATION FLAGS]", RunCommand},
      {"report", "NETLIST [--from RESULT.csv] [--check] [run options]: the metrics against their limits", ReportCommand},
      {"check", "NETLIST [--set ...]: load, structural and index checks, unknowns, warnings; no simulation", Check},
      {"vars", "NETLIST [--set ...] [--json]: every output name with its unit and kind", Vars},
      {"plot", "RESULT.csv... --y NAME[:UNIT][+NAME...] ... [--x NAME[:UNIT]] [-o OUT.png]: gnuplot PNG", Plot},
      {"components", "[--json | --markdown]: every component type, its ports and parameters", Components},
      {"schema", "[--subcircuit] > netlist.schema.json: the netlist format's JSON Schema, for editors", SchemaCommand},
      {"sweep", "SPEC.json [-o OUT.h5] [--jobs N] [--restart] [--check]: parameter sweeps, ensembles, fault campaigns",
       Sweep},
      {"fit", "SPEC.json [-o DIR] [--jobs N]: netlist parameters estimated from measured data, standard errors, correlations",
       Fit},
      {"linearize", "NETLIST --input NAME --output NAME [--at steady|T] [-o OUT.json]: E, A, B, C, D, poles", Linearize},
      {"freqresp", "NETLIST --input NAME --output NAME[:UNIT] --f-min F --f-max F -o bode.csv [--plot bode.png]",
       FrequencyResponse},
  };
  return commands;
}

std::string Usage() {
  std::string out = "usage: hydromech COMMAND ... (hydromech COMMAND --help for its options)\n";
  for (const Command& c : Commands()) out += std::string("  hydromech ") + c.name + " " + c.synopsis + "\n";
  return out + "exit codes: 0 success, 2 bad input, 3 solver failure, 4 a limit failed (report --check), 1 internal error\n";
}

int Main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
      std::fputs(Usage().c_str(), args.empty() ? stderr : stdout);
      return args.empty() ? 2 : 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    std::vector<std::string> names;
    for (const Command& c : Commands()) {
      if (args[0] == c.name) return c.run(rest);
      names.push_back(c.name);
    }
    throw core::InputError("unknown command " + args[0] + core::DidYouMean(args[0], names) + "\n" + Usage());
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
