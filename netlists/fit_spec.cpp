#include "netlists/fit_spec.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/json_access.hpp"

namespace hydromech::netlists {

namespace {

namespace fs = std::filesystem;
using core::InputError;

/// A bound or truth of a parameter: same dimension as its start value.
double SameDimension(const Json& v, const std::string& path, const Written& start) {
  const Written w = WrittenQuantity(v, path);
  if (!w.unit.empty() && !start.unit.empty() && w.dim != start.dim) {
    throw InputError(path + ": " + core::DescribeDimension(w.dim) + ", but the start value is " +
                     core::DescribeDimension(start.dim));
  }
  return w.si;
}

/// "R": {"start": "0.3 %", "lower": "0 %", "upper": "5 %", "truth": "0.5 %"}.
FitParameter ParseParameter(const std::string& name, const Json& entry, const std::string& path) {
  ExpectObject(entry, path, "an object {\"start\": ..., \"lower\": ..., \"upper\": ...}");
  CheckKeys(entry, path, {"start", "lower", "upper", "truth", "doc"});
  FitParameter p;
  p.name = name;
  p.path = path;
  const Written start = WrittenQuantity(Require(entry, "start", path), Member(path, "start"));
  p.start = start.si;
  p.unit = start.unit;
  p.scale = start.scale;
  if (const Json* v = Find(entry, "lower")) p.lower = SameDimension(*v, Member(path, "lower"), start);
  if (const Json* v = Find(entry, "upper")) p.upper = SameDimension(*v, Member(path, "upper"), start);
  p.truth = std::numeric_limits<double>::quiet_NaN();
  if (const Json* v = Find(entry, "truth")) p.truth = SameDimension(*v, Member(path, "truth"), start);
  if (!(p.lower < p.upper)) throw InputError(path + ": lower must be below upper");
  if (!(p.start >= p.lower && p.start <= p.upper)) throw InputError(Member(path, "start") + ": outside [lower, upper]");
  return p;
}

/// "columns": {"p_brake": {"output": "p_brake", "sigma": "0.05 bar"}, ...}
std::vector<FitColumn> ParseColumns(const Json& obj, const std::string& path) {
  ExpectObject(obj, path, "an object {CSV_COLUMN: {\"output\": ..., \"sigma\": ...}}");
  if (obj.empty()) throw InputError(path + ": no columns (name at least one measured column)");
  std::vector<FitColumn> out;
  for (const auto& [name, entry] : obj.items()) {
    const std::string where = Member(path, name);
    ExpectObject(entry, where, "an object {\"output\": ..., \"sigma\": ...}");
    CheckKeys(entry, where, {"output", "sigma"});
    FitColumn c;
    c.column = name;
    c.path = where;
    c.output = OptionalString(entry, "output", where, name);
    c.sigma = WrittenQuantity(Require(entry, "sigma", where), Member(where, "sigma")).si;
    if (!(c.sigma > 0.0)) throw InputError(Member(where, "sigma") + ": must be positive (the noise level)");
    out.push_back(c);
  }
  return out;
}

FitExperiment ParseExperiment(const Json& entry, const std::string& path, const std::string& dir, size_t index) {
  ExpectObject(entry, path);
  CheckKeys(entry, path, {"name", "doc", "set", "data", "columns", "from", "to"});
  FitExperiment e;
  e.path = path;
  e.name = OptionalString(entry, "name", path, "experiment" + std::to_string(index + 1));
  if (const Json* set = Find(entry, "set")) e.overrides = OverridesOf(*set, Member(path, "set"));
  e.data = PathIn(dir, ExpectString(Require(entry, "data", path), Member(path, "data"), "a CSV file name"));
  e.columns = ParseColumns(Require(entry, "columns", path), Member(path, "columns"));
  if (const Json* v = Find(entry, "from")) e.from = WrittenQuantity(*v, Member(path, "from")).si;
  if (const Json* v = Find(entry, "to")) e.to = WrittenQuantity(*v, Member(path, "to")).si;
  if (!(e.from < e.to)) throw InputError(path + ": \"from\" must be before \"to\"");
  return e;
}

void ParseSettings(const Json& root, FitSpec& spec) {
  const std::string method = OptionalString(root, "sensitivities", "", "auto");
  if (method != "auto" && method != "forward" && method != "central-differences") {
    throw InputError("sensitivities: expected \"auto\", \"forward\" (IDAS) or \"central-differences\", got \"" + method +
                     "\"");
  }
  spec.sensitivities = method == "auto"      ? SensitivityMethod::kAuto
                       : method == "forward" ? SensitivityMethod::kForward
                                             : SensitivityMethod::kCentralDifferences;
  const std::string errors = OptionalString(root, "standard_errors", "", "sigma");
  if (errors != "sigma" && errors != "residuals") {
    throw InputError("standard_errors: expected \"sigma\" (the columns' sigma are the noise levels) or \"residuals\" "
                     "(scaled by the residual variance), got \"" + errors + "\"");
  }
  spec.errors_from_residuals = errors == "residuals";
  if (const Json* v = Find(root, "max_iterations")) {
    if (!v->is_number_integer() || v->get<long>() < 0 || v->get<long>() > 10000) {
      FailType(*v, "max_iterations", "a whole number 0-10000");
    }
    spec.max_iterations = v->get<int>();
  }
  if (const Json* v = Find(root, "correlation_limit")) {
    if (!v->is_number() || !(v->get<double>() > 0.0 && v->get<double>() < 1.0)) {
      FailType(*v, "correlation_limit", "a number between 0 and 1");
    }
    spec.correlation_limit = v->get<double>();
  }
}

}  // namespace

FitSpec ParseFitSpec(const std::string& text, const std::string& path) {
  const Json root = ParseJson(text, path);
  ExpectObject(root, "", "an object (the fit spec)");
  CheckKeys(root, "", {"$schema", "name", "description", "netlist", "set", "simulation", "parameters", "experiments",
                       "sensitivities", "max_iterations", "correlation_limit", "standard_errors"});
  FitSpec spec;
  spec.path = path;
  spec.dir = fs::absolute(fs::path(path)).parent_path().string();
  spec.text = text;
  spec.name = OptionalString(root, "name", "", fs::path(path).stem().string());
  spec.netlist = PathIn(spec.dir, ExpectString(Require(root, "netlist", ""), "netlist", "a netlist file name"));
  if (const Json* set = Find(root, "set")) spec.overrides = OverridesOf(*set, "set");
  if (const Json* sim = Find(root, "simulation")) spec.simulation = ExpectObject(*sim, "simulation").dump();
  const Json& params = ExpectObject(Require(root, "parameters", ""), "parameters");
  if (params.empty()) throw InputError("parameters: none to estimate");
  for (const auto& [name, entry] : params.items()) {
    spec.parameters.push_back(ParseParameter(name, entry, Member("parameters", name)));
  }
  const Json& experiments = ExpectArray(Require(root, "experiments", ""), "experiments");
  if (experiments.empty()) throw InputError("experiments: none (give at least one measured experiment)");
  for (size_t i = 0; i < experiments.size(); ++i) {
    spec.experiments.push_back(ParseExperiment(experiments[i], Element("experiments", i), spec.dir, i));
  }
  ParseSettings(root, spec);
  return spec;
}

FitSpec LoadFitSpec(const std::string& path) { return ParseFitSpec(ReadFile(path, "fit spec"), path); }

std::string ExperimentNetlistText(const FitSpec& spec) {
  Json doc = Json::object();
  doc["extends"] = spec.netlist;
  if (!spec.simulation.empty()) doc["simulation"] = Json::parse(spec.simulation);
  return doc.dump();
}

std::vector<Override> ExperimentOverrides(const FitSpec& spec, const FitExperiment& e, const std::vector<double>& theta) {
  std::vector<Override> out = spec.overrides;
  out.insert(out.end(), e.overrides.begin(), e.overrides.end());
  for (size_t i = 0; i < spec.parameters.size(); ++i) {
    out.push_back({spec.parameters[i].name, core::RoundTripText(theta.at(i))});
  }
  return out;
}

}  // namespace hydromech::netlists
