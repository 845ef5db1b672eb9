// What the CLI's commands share: the simulation flags of solvers::SimulationOptionTable(),
// quantity arguments, JSON text.
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "solvers/cli/commands.hpp"

namespace hydromech::cli {

int ParseJobs(const std::string& text) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 1 || n > 1024) throw core::InputError("--jobs: expected 1 to 1024, got " + text);
  return static_cast<int>(n);
}

double ParseQuantityArgument(const std::string& flag, const std::string& text, const char* unit) {
  try {
    return core::ToSi(core::ParseQuantity(text), core::ParseUnit(unit), text);
  } catch (const core::InputError& e) {
    throw core::InputError(flag + ": " + e.what());
  }
}

bool TakeSimulationFlag(const std::vector<std::string>& args, size_t& i, SimulationFlags& flags) {
  const solvers::SimulationOption* o = solvers::FindSimulationFlag(args[i]);
  if (o == nullptr) return false;
  if (o->kind == solvers::SimulationOption::Kind::kSwitch) {
    flags.push_back({o, o->off_flag != nullptr && args[i] == o->off_flag ? "off" : "on"});
    return true;
  }
  if (i + 1 >= args.size()) throw core::InputError(args[i] + ": expects a value");
  flags.push_back({o, args[++i]});
  return true;
}

solvers::SimulationOptions WithFlags(solvers::SimulationOptions options, const SimulationFlags& flags) {
  using Kind = solvers::SimulationOption::Kind;
  for (const auto& [o, text] : flags) {
    if (o->kind == Kind::kReal) solvers::SetReal(options, *o, ParseQuantityArgument(o->flag, text, o->unit), o->flag);
    if (o->kind == Kind::kInit) solvers::SetInit(options, text, o->flag);
    if (o->kind == Kind::kSwitch) options.*o->on = text == "on";
  }
  solvers::Validate(options);
  return options;
}

}  // namespace hydromech::cli
