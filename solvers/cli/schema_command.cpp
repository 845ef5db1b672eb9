// hydromech schema: the JSON Schema of the netlist format (netlists/schema.hpp) on stdout.
#include <cstdio>
#include <iostream>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/schema.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"

namespace hydromech::cli {

namespace {

struct SchemaArguments {
  bool subcircuit = false;
};

const CommandSpec<SchemaArguments>& SchemaSpec() {
  static const CommandSpec<SchemaArguments> spec{
      "schema", "[--subcircuit] > netlist.schema.json",
      "the JSON Schema (draft 2020-12) of a netlist, generated from the component declarations: an editor with a "
      "JSON-schema plugin completes and checks netlists with it (a \"$schema\" key or the editor's settings; "
      "README.md, docs/netlist-format.md)",
      {{{"--subcircuit"}, "", "the schema of a subcircuit file (netlists/library/*.json) instead",
        [](SchemaArguments& a, const std::string&) { a.subcircuit = true; }}},
      false, ""};
  return spec;
}

}  // namespace

int Schema(const std::vector<std::string>& args, const std::string& library_dir) {
  SchemaArguments a;
  std::vector<std::string> positionals;
  if (!ParseCommand(SchemaSpec(), args, a, positionals, nullptr)) {
    std::fputs(CommandHelp(SchemaSpec()).c_str(), stdout);
    return 0;
  }
  if (!positionals.empty()) throw core::InputError("schema: unexpected argument " + positionals[0] + " (it takes none)");
  std::cout << netlists::NetlistSchema(DefaultRegistry(), {library_dir, a.subcircuit});
  return 0;
}

}  // namespace hydromech::cli
