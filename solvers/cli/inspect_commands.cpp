// hydromech check / vars: what a netlist is, without simulating it.
//   hydromech check NETLIST [--set NAME=VALUE]... [SIMULATION FLAGS]
//   hydromech vars NETLIST [--set NAME=VALUE]... [--json]
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "netlists/loader.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"
#include "solvers/metrics.hpp"
#include "solvers/report.hpp"

namespace hydromech::cli {

namespace {

struct InspectArguments {
  std::vector<netlists::Override> overrides;
  SimulationFlags settings;
  bool json = false;
};

const CommandSpec<InspectArguments>& InspectSpec(bool vars) {
  using A = InspectArguments;
  const CliOption<A> set{{"--set"}, "NAME=VALUE", "a netlist or component parameter, as for run; repeatable",
                         [](A& a, const std::string& v) { a.overrides.push_back(netlists::ParseOverride(v)); }};
  static const CommandSpec<A> check{
      "check", "NETLIST [options]",
      "loads the netlist (JSON paths, units, parameters), builds the network (connections, structural rank, index, "
      "terminations), checks its simulation settings and metrics; prints the unknowns and warnings; exit 0 or 2",
      {set}, true, ""};
  static const CommandSpec<A> list{
      "vars", "NETLIST [options]",
      "every name an output, --output, a metric or linearize accepts: its SI unit and kind (across: a node's "
      "pressure/position/angle; through: a port's flow/force/torque; signal; internal; derivative; alias)",
      {set, {{"--json"}, "", "as a JSON array", [](A& a, const std::string&) { a.json = true; }}}, false, ""};
  return vars ? list : check;
}

/// Parses the arguments; nullopt-like: returns false for --help (printed).
bool Parse(bool vars, const std::vector<std::string>& args, InspectArguments& a, std::string& netlist) {
  const CommandSpec<InspectArguments>& spec = InspectSpec(vars);
  std::vector<std::string> positionals;
  if (!ParseCommand(spec, args, a, positionals, &a.settings)) {
    std::fputs(CommandHelp(spec).c_str(), stdout);
    return false;
  }
  if (positionals.size() != 1) {
    throw core::InputError(spec.name + ": expected one NETLIST (hydromech " + spec.name + " --help)");
  }
  netlist = positionals[0];
  return true;
}

}  // namespace

int Check(const std::vector<std::string>& args) {
  InspectArguments a;
  std::string path;
  if (!Parse(false, args, a, path)) return 0;
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(path, a.overrides, DefaultRegistry());
  const solvers::SimulationOptions opt = WithFlags(net.simulation, a.settings);
  const core::Network& n = *net.network;
  if (!net.metrics.empty()) {
    solvers::CheckMetrics(net.metrics, netlists::SelectColumns(net, "").names, net.parameters, opt.t0, opt.t_end);
    solvers::CheckReport(net.report, netlists::SelectColumns(net, "").names, net.parameters);
  }
  const int differential = static_cast<int>(std::count(n.differential().begin(), n.differential().end(), 1.0));
  std::printf("%s: ok\n  %d component instances, %d unknowns (%d differential, %d algebraic), %ld nonzeros in the "
              "Jacobian\n  %d modes (events), %zu outputs, %zu metrics\n  t = %g..%g s, rtol %g, init %s\n",
              path.c_str(), n.num_instances(), n.size(), differential, n.size() - differential,
              static_cast<long>(n.nnz()), n.num_modes(), net.outputs.size(), net.metrics.size(), opt.t0, opt.t_end,
              opt.rtol, opt.init == solvers::InitMode::kSteady ? "steady" : "given");
  std::vector<double> y(n.size()), yp(n.size());
  n.Start(y.data(), yp.data());
  const std::vector<std::string> warnings = n.TerminationWarnings(y.data());
  for (const std::string& w : warnings) std::fprintf(stderr, "warning (at the start values): %s\n", w.c_str());
  return 0;
}

int Vars(const std::vector<std::string>& args) {
  InspectArguments a;
  std::string path;
  if (!Parse(true, args, a, path)) return 0;
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(path, a.overrides, DefaultRegistry());
  std::vector<core::Network::ProbeEntry> entries;
  for (size_t i = 0; i < net.outputs.size(); ++i) {
    if (net.outputs[i].name == net.outputs[i].variable) continue;  // a plain probe, listed below
    entries.push_back({net.outputs[i].name, net.outputs[i].unit, "alias", "= " + net.outputs[i].variable});
  }
  for (core::Network::ProbeEntry& e : net.network->ListProbes()) entries.push_back(std::move(e));
  if (a.json) {
    std::printf("[");
    for (size_t k = 0; k < entries.size(); ++k) {
      std::printf("%s\n  {\"name\": %s, \"unit\": %s, \"kind\": %s, \"doc\": %s}", k ? "," : "",
                  JsonString(entries[k].name).c_str(), JsonString(entries[k].unit).c_str(),
                  JsonString(entries[k].kind).c_str(), JsonString(entries[k].doc).c_str());
    }
    std::printf("\n]\n");
    return 0;
  }
  size_t width = 4;
  for (const auto& e : entries) width = std::max(width, e.name.size());
  std::printf("%-*s  %-8s  %-10s  %s\n", static_cast<int>(width), "name", "unit", "kind", "what");
  for (const auto& e : entries) {
    std::printf("%-*s  %-8s  %-10s  %s\n", static_cast<int>(width), e.name.c_str(), e.unit.empty() ? "-" : e.unit.c_str(),
                e.kind.c_str(), e.doc.c_str());
  }
  return 0;
}

}  // namespace hydromech::cli
