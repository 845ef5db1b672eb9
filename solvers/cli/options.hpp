#pragma once
// The one table of a command's options: the parser, `--help` and "did you mean" all read it.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "solvers/cli/commands.hpp"

namespace hydromech::cli {

/// One option: its flags ("-o", "--out"), the name of its value ("" for a switch), its help
/// line and what it does to the command's arguments.
template <class Args>
struct CliOption {
  std::vector<std::string> flags;
  std::string value;
  std::string help;
  std::function<void(Args&, const std::string&)> apply;
};

/// A command: its name, the positional arguments, one line of what it does, its options,
/// and whether the simulation flags of solvers::SimulationOptionTable() apply.
template <class Args>
struct CommandSpec {
  std::string name, synopsis, summary;
  std::vector<CliOption<Args>> options;
  bool simulation_flags = false;
  std::string notes;  // more help after the options
};

/// Every flag the command accepts (for "did you mean").
template <class Args>
std::vector<std::string> AllFlags(const CommandSpec<Args>& spec) {
  std::vector<std::string> flags = {"--help"};
  for (const CliOption<Args>& o : spec.options) flags.insert(flags.end(), o.flags.begin(), o.flags.end());
  if (spec.simulation_flags) {
    for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) {
      flags.push_back(o.flag);
      if (o.off_flag != nullptr) flags.push_back(o.off_flag);
    }
  }
  return flags;
}

/// `hydromech NAME --help`, generated from the table.
template <class Args>
std::string CommandHelp(const CommandSpec<Args>& spec) {
  std::string out = "usage: hydromech " + spec.name + " " + spec.synopsis + "\n  " + spec.summary + "\noptions:\n";
  for (const CliOption<Args>& o : spec.options) {
    std::string left;
    for (const std::string& f : o.flags) left += (left.empty() ? "" : ", ") + f;
    if (!o.value.empty()) left += " " + o.value;
    char line[512];
    std::snprintf(line, sizeof line, "  %-28s %s\n", left.c_str(), o.help.c_str());
    out += line;
  }
  out += "  -h, --help                   this text\n";
  if (spec.simulation_flags) {
    out += "simulation flags (over the netlist's \"simulation\" block; values in units, e.g. 250ms):\n" +
           solvers::SimulationFlagsHelp();
  }
  return out + spec.notes;
}

/// Parses args by the table into a; positional arguments go to `positionals`, simulation
/// flags to `settings` (when the command takes them). Returns false when --help was asked.
template <class Args>
bool ParseCommand(const CommandSpec<Args>& spec, const std::vector<std::string>& args, Args& a,
                  std::vector<std::string>& positionals, SimulationFlags* settings) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s == "-h" || s == "--help") return false;
    if (spec.simulation_flags && settings != nullptr && TakeSimulationFlag(args, i, *settings)) continue;
    const CliOption<Args>* hit = nullptr;
    for (const CliOption<Args>& o : spec.options) {
      for (const std::string& f : o.flags) hit = f == s ? &o : hit;
    }
    if (hit != nullptr) {
      if (!hit->value.empty() && i + 1 >= args.size()) throw core::InputError(s + ": expects a value (" + hit->value + ")");
      hit->apply(a, hit->value.empty() ? std::string() : args[++i]);
    } else if (s.size() > 1 && s[0] == '-') {
      throw core::InputError(spec.name + ": unknown option " + s + core::DidYouMean(s, AllFlags(spec)) +
                             " (hydromech " + spec.name + " --help)");
    } else {
      positionals.push_back(s);
    }
  }
  return true;
}

}  // namespace hydromech::cli
