#include "netlists/sweep_spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/json_access.hpp"

namespace hydromech::netlists {

namespace {

namespace fs = std::filesystem;
using core::InputError;
using solvers::sweep::Axis;
using solvers::sweep::Method;

const std::set<std::string>& SpecKeys() {
  static const std::set<std::string> keys = {"$schema", "name",    "description", "netlist", "scenarios",
                                             "set",     "parameters", "sampling", "metrics", "simulation",
                                             "traces",  "outputs", "faults",      "nominal", "run_wall_limit"};
  return keys;
}

/// Several quantities of one axis: same dimension; the first's unit is the axis's.
std::vector<Written> WrittenList(const Json& list, const std::string& path, size_t count) {
  ExpectArray(list, path);
  if (count > 0 && list.size() != count) {
    throw InputError(path + ": expected " + std::to_string(count) + " values, got " + std::to_string(list.size()));
  }
  std::vector<Written> out;
  for (size_t i = 0; i < list.size(); ++i) {
    out.push_back(WrittenQuantity(list[i], Element(path, i)));
    if (out.back().dim != out.front().dim) {
      throw InputError(Element(path, i) + ": " + core::DescribeDimension(out.back().dim) + ", but " +
                       Element(path, 0) + " is " + core::DescribeDimension(out.front().dim));
    }
  }
  return out;
}

void SetUnit(SweepParameter& p, const Written& w) {
  p.unit = w.unit;
  p.scale = w.scale;
}

/// {"values": [...]}: quantities, or words (a choice of "form": ["PQ", "QP"]).
void ParseValues(const Json& list, const std::string& path, SweepParameter& p) {
  ExpectArray(list, path);
  if (list.empty()) throw InputError(path + ": an empty list (give at least one value)");
  bool words = false;
  for (const Json& v : list) {
    if (v.is_string()) {
      try {
        core::ParseQuantity(v.get<std::string>());
      } catch (const InputError&) {
        words = true;
      }
    }
  }
  p.axis.kind = Axis::Kind::kValues;
  if (words) {
    for (size_t i = 0; i < list.size(); ++i) {
      p.labels.push_back(ExpectString(list[i], Element(path, i), "a string like the others"));
      p.axis.values.push_back(static_cast<double>(i));
    }
    return;
  }
  const std::vector<Written> w = WrittenList(list, path, 0);
  SetUnit(p, w.front());
  for (const Written& x : w) p.axis.values.push_back(x.si);
}

bool LogScale(const Json& entry, const std::string& path) {
  const std::string scale = OptionalString(entry, "scale", path, "linear");
  if (scale != "linear" && scale != "log") {
    throw InputError(Member(path, "scale") + ": expected \"linear\" or \"log\", got \"" + scale + "\"");
  }
  return scale == "log";
}

void ParseRange(const Json& entry, const std::string& path, SweepParameter& p, bool uniform) {
  const std::string key = uniform ? "uniform" : "range";
  const std::vector<Written> w = WrittenList(entry[key], Member(path, key), 2);
  SetUnit(p, w[0]);
  p.axis.lo = w[0].si;
  p.axis.hi = w[1].si;
  if (!(p.axis.lo < p.axis.hi)) throw InputError(Member(path, key) + ": the first value must be below the second");
  const bool log = LogScale(entry, path);
  if (log && p.axis.lo <= 0.0) throw InputError(Member(path, key) + ": a log scale needs positive bounds");
  if (uniform) {
    p.axis.kind = log ? Axis::Kind::kLogUniform : Axis::Kind::kUniform;
    return;
  }
  p.axis.kind = log ? Axis::Kind::kLog : Axis::Kind::kLinear;
  const Json& steps = Require(entry, "steps", path);
  if (!steps.is_number_integer() || steps.get<long long>() < 2 || steps.get<long long>() > 100000) {
    FailType(steps, Member(path, "steps"), "an integer from 2 to 100000");
  }
  p.axis.steps = steps.get<int>();
}

SweepParameter ParseParameter(const std::string& name, const Json& entry, const std::string& path) {
  ExpectObject(entry, path, "an object {\"values\"|\"range\"|\"uniform\"|\"normal\": ...}");
  SweepParameter p;
  p.axis.name = name;
  p.path = path;
  int forms = 0;
  for (const char* k : {"values", "range", "uniform", "normal"}) forms += entry.contains(k) ? 1 : 0;
  if (forms != 1) throw InputError(path + ": give exactly one of \"values\", \"range\", \"uniform\", \"normal\"");
  if (entry.contains("values")) {
    CheckKeys(entry, path, {"values", "doc"});
    ParseValues(entry["values"], Member(path, "values"), p);
  } else if (entry.contains("range")) {
    CheckKeys(entry, path, {"range", "steps", "scale", "doc"});
    ParseRange(entry, path, p, false);
  } else if (entry.contains("uniform")) {
    CheckKeys(entry, path, {"uniform", "scale", "doc"});
    ParseRange(entry, path, p, true);
  } else {
    CheckKeys(entry, path, {"normal", "doc"});
    const std::vector<Written> w = WrittenList(entry["normal"], Member(path, "normal"), 2);
    if (!(w[1].si > 0.0)) throw InputError(Member(path, "normal") + ": the standard deviation must be positive");
    SetUnit(p, w[0]);
    p.axis.kind = Axis::Kind::kNormal;
    p.axis.mean = w[0].si;
    p.axis.sd = w[1].si;
  }
  return p;
}

void ParseSampling(const Json& root, SweepSpec& spec) {
  const Json& s = OptionalObject(root, "sampling", "", "an object {\"method\": ..., \"runs\": N, \"seed\": S}");
  CheckKeys(s, "sampling", {"method", "runs", "seed"});
  static const std::map<std::string, Method> methods = {{"grid", Method::kGrid},
                                                        {"random", Method::kRandom},
                                                        {"latin-hypercube", Method::kLatinHypercube},
                                                        {"sobol", Method::kSobol}};
  const std::string method = OptionalString(s, "method", "sampling", "grid");
  const auto it = methods.find(method);
  if (it == methods.end()) {
    throw InputError("sampling.method: unknown method \"" + method +
                     "\" (expected grid, random, latin-hypercube or sobol)");
  }
  spec.design.method = it->second;
  if (const Json* seed = Find(s, "seed")) {
    if (!seed->is_number_unsigned()) FailType(*seed, "sampling.seed", "a non-negative integer");
    spec.design.seed = seed->get<std::uint64_t>();
  }
  if (spec.design.method == Method::kGrid) {
    if (s.contains("runs")) throw InputError("sampling.runs: a grid has as many runs as its levels' product");
    for (const SweepParameter& p : spec.parameters) {
      if (!p.axis.Discrete()) {
        throw InputError(p.path + ": a grid needs \"values\" or a \"range\" with \"steps\" (a \"uniform\" or "
                                  "\"normal\" parameter needs sampling.method random, latin-hypercube or sobol)");
      }
    }
    return;
  }
  const Json& runs = Require(s, "runs", "sampling");
  if (!runs.is_number_integer() || runs.get<long long>() < 1 || runs.get<long long>() > 10000000) {
    FailType(runs, "sampling.runs", "an integer from 1 to 10000000");
  }
  spec.design.runs = runs.get<int>();
}

void ParseScenarios(const Json& root, SweepSpec& spec) {
  if (root.contains("netlist") == root.contains("scenarios")) {
    throw InputError(spec.path + ": give \"netlist\" (one netlist) or \"scenarios\" ({name: netlist})");
  }
  if (const Json* n = Find(root, "netlist")) {
    const std::string file = ExpectString(*n, "netlist", "a netlist file, relative to the spec");
    spec.scenarios.push_back({fs::path(file).stem().string(), PathIn(spec.dir, file), {}});
    return;
  }
  const Json& all = ExpectObject(root["scenarios"], "scenarios", "an object {name: netlist or {\"netlist\", \"set\"}}");
  if (all.empty()) throw InputError("scenarios: empty (name at least one netlist)");
  for (const auto& [name, entry] : all.items()) {
    const std::string path = Member("scenarios", name);
    SweepScenario sc{name, "", {}};
    if (entry.is_string()) {
      sc.netlist = PathIn(spec.dir, entry.get<std::string>());
    } else {
      ExpectObject(entry, path, "a netlist file or {\"netlist\": FILE, \"set\": {...}}");
      CheckKeys(entry, path, {"netlist", "set", "doc"});
      sc.netlist = PathIn(spec.dir, ExpectString(Require(entry, "netlist", path), Member(path, "netlist")));
      if (const Json* set = Find(entry, "set")) sc.overrides = OverridesOf(*set, Member(path, "set"));
    }
    spec.scenarios.push_back(std::move(sc));
  }
}

void ParseFaults(const Json& root, SweepSpec& spec) {
  if (const Json* nominal = Find(root, "nominal")) spec.nominal = ExpectBool(*nominal, "nominal");
  const Json* faults = Find(root, "faults");
  if (faults == nullptr) {
    if (!spec.nominal) throw InputError("nominal: false needs \"faults\"");
    return;
  }
  ExpectArray(*faults, "faults", "an array of {\"name\", \"set\" and/or \"edit\"}");
  std::set<std::string> names;
  for (size_t i = 0; i < faults->size(); ++i) {
    const std::string path = Element("faults", i);
    const Json& f = ExpectObject((*faults)[i], path, "an object {\"name\", \"set\" and/or \"edit\"}");
    CheckKeys(f, path, {"name", "doc", "set", "edit"});
    SweepFault fault;
    fault.name = ExpectString(Require(f, "name", path), Member(path, "name"));
    if (fault.name.empty() || !names.insert(fault.name).second) {
      throw InputError(Member(path, "name") + ": empty or used twice (\"" + fault.name + "\")");
    }
    fault.doc = OptionalString(f, "doc", path);
    if (const Json* set = Find(f, "set")) fault.overrides = OverridesOf(*set, Member(path, "set"));
    if (const Json* edit = Find(f, "edit")) {
      ExpectObject(*edit, Member(path, "edit"), "a netlist edit {\"components\", \"connections\", ...}");
      if (edit->contains("extends")) throw InputError(Member(path, "edit") + ".extends: an edit extends its scenario");
      fault.edit = edit->dump();
    }
    if (fault.overrides.empty() && fault.edit.empty()) throw InputError(path + ": a fault needs \"set\" or \"edit\"");
    spec.faults.push_back(std::move(fault));
  }
}

void ParseTraces(const Json& root, SweepSpec& spec) {
  const Json* t = Find(root, "traces");
  if (t != nullptr && t->is_string()) {
    const std::string keep = t->get<std::string>();
    if (keep != "none" && keep != "full") {
      throw InputError("traces: expected \"none\", \"full\" or {\"every\": N}, got \"" + keep + "\"");
    }
    spec.traces = keep == "full" ? TraceKeep::kFull : TraceKeep::kNone;
  } else if (t != nullptr) {
    ExpectObject(*t, "traces", "\"none\", \"full\" or {\"every\": N}");
    CheckKeys(*t, "traces", {"every"});
    const Json& every = Require(*t, "every", "traces");
    if (!every.is_number_integer() || every.get<long long>() < 1 || every.get<long long>() > 1000000) {
      FailType(every, "traces.every", "an integer from 1 to 1000000");
    }
    spec.traces = TraceKeep::kDecimated;
    spec.every = every.get<int>();
  }
  if (const Json* o = Find(root, "outputs")) {
    if (o->is_string()) {
      spec.outputs = o->get<std::string>();
    } else {
      ExpectArray(*o, "outputs", "a list of output names (\"p_brake:bar\")");
      for (size_t i = 0; i < o->size(); ++i) {
        if (i > 0) spec.outputs += ',';
        spec.outputs += ExpectString((*o)[i], Element("outputs", i), "an output name");
      }
    }
    if (spec.outputs.empty()) throw InputError("outputs: empty (leave it out for the netlist's outputs)");
  }
}

}  // namespace

std::string SweepParameter::OverrideText(double si) const {
  if (!labels.empty()) return labels.at(static_cast<size_t>(si));
  const std::string v = core::RoundTripText(si / scale);
  return unit.empty() ? v : v + " " + unit;
}

SweepSpec ParseSweepSpec(const std::string& text, const std::string& path) {
  SweepSpec spec;
  spec.path = path;
  spec.dir = fs::absolute(fs::path(path)).parent_path().string();
  spec.text = text;
  const Json root = ParseJson(text, path);
  ExpectObject(root, path, "a sweep spec object (docs/sweeps.md)");
  CheckKeys(root, "", SpecKeys());
  spec.name = OptionalString(root, "name", "", fs::path(path).stem().string());
  ParseScenarios(root, spec);
  if (const Json* set = Find(root, "set")) spec.overrides = OverridesOf(*set, "set");
  const Json& params = OptionalObject(root, "parameters", "", "an object {NAME: {\"values\"|\"range\"|...}}");
  for (const auto& [name, entry] : params.items()) {
    spec.parameters.push_back(ParseParameter(name, entry, Member("parameters", name)));
  }
  ParseSampling(root, spec);
  if (const Json* m = Find(root, "metrics")) spec.metrics = ExpectObject(*m, "metrics").dump();
  if (const Json* s = Find(root, "simulation")) spec.simulation = ExpectObject(*s, "simulation").dump();
  ParseTraces(root, spec);
  ParseFaults(root, spec);
  if (const Json* w = Find(root, "run_wall_limit")) {
    const Written limit = WrittenQuantity(*w, "run_wall_limit");
    if (!(limit.si > 0.0)) throw InputError("run_wall_limit: expected a positive time (\"60 s\")");
    spec.run_wall_limit = limit.si;
  }
  return spec;
}

SweepSpec LoadSweepSpec(const std::string& path) { return ParseSweepSpec(ReadFile(path, "sweep spec"), path); }

std::vector<SweepRun> PlanRuns(const SweepSpec& spec, int samples) {
  std::vector<int> faults;
  if (spec.nominal) faults.push_back(-1);
  for (size_t f = 0; f < spec.faults.size(); ++f) faults.push_back(static_cast<int>(f));
  std::vector<SweepRun> runs;
  for (size_t s = 0; s < spec.scenarios.size(); ++s) {
    for (const int f : faults) {
      for (int k = 0; k < samples; ++k) {
        runs.push_back({static_cast<int>(runs.size()), static_cast<int>(s), f, k});
      }
    }
  }
  return runs;
}

std::string RunNetlistText(const SweepSpec& spec, const SweepRun& run) {
  Json doc = Json::object();
  if (run.fault >= 0 && !spec.faults[run.fault].edit.empty()) doc = Json::parse(spec.faults[run.fault].edit);
  doc["extends"] = spec.scenarios.at(run.scenario).netlist;
  for (const auto& [key, text] : {std::pair{"metrics", &spec.metrics}, std::pair{"simulation", &spec.simulation}}) {
    if (text->empty()) continue;
    Json block = Json::parse(*text);
    if (const Json* own = Find(doc, key)) block.update(*own);  // the fault's edit has the last word
    doc[key] = block;
  }
  return doc.dump();
}

std::vector<Override> RunOverrides(const SweepSpec& spec, const SweepRun& run, const std::vector<double>& sample) {
  std::vector<Override> out = spec.overrides;
  const SweepScenario& sc = spec.scenarios.at(run.scenario);
  out.insert(out.end(), sc.overrides.begin(), sc.overrides.end());
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    out.push_back({spec.parameters[k].axis.name, spec.parameters[k].OverrideText(sample.at(k))});
  }
  if (run.fault >= 0) {
    const SweepFault& f = spec.faults[run.fault];
    out.insert(out.end(), f.overrides.begin(), f.overrides.end());
  }
  return out;
}

}  // namespace hydromech::netlists
