#include "netlists/metric_specs.hpp"

#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "netlists/netlist_keys.hpp"

namespace hydromech::netlists {

namespace {

using Kind = solvers::MetricSpec::Kind;

const std::map<std::string, Kind>& Kinds() {
  static const std::map<std::string, Kind> kinds = {
      {"at", Kind::kAt},     {"final", Kind::kFinal}, {"crossing", Kind::kCrossing}, {"min", Kind::kMin},
      {"max", Kind::kMax},   {"mean", Kind::kMean},   {"peak", Kind::kPeak},         {"change", Kind::kChange},
      {"integral", Kind::kIntegral}, {"expr", Kind::kExpression}, {"resonance", Kind::kResonance}};
  return kinds;
}

/// A field that is a number, a quantity or an expression, kept as text.
std::string Text(const Json& obj, const std::string& key, const std::string& path) {
  const Json* v = Find(obj, key);
  if (v == nullptr) return "";
  if (v->is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v->get<double>());
    return buf;
  }
  return ExpectString(*v, Member(path, key), "a number, a quantity or an expression");
}

Kind KindOf(const Json& m, const std::string& path) {
  const std::string kind = ExpectString(Require(m, "kind", path), Member(path, "kind"));
  const auto it = Kinds().find(kind);
  if (it != Kinds().end()) return it->second;
  std::string names;
  for (const auto& [name, k] : Kinds()) names += " " + name;
  throw core::InputError(Member(path, "kind") + ": unknown kind \"" + kind + "\" (expected one of:" + names + ")");
}

/// A crossing's "direction" -> the sign the loader stores.
const std::vector<std::pair<std::string, int>>& Directions() {
  static const std::vector<std::pair<std::string, int>> directions = {{"rising", 1}, {"falling", -1}, {"either", 0}};
  return directions;
}

int DirectionOf(const Json& m, const std::string& path) {
  const std::string d = OptionalString(m, "direction", path, "either");
  for (const auto& [name, sign] : Directions()) {
    if (d == name) return sign;
  }
  throw core::InputError(Member(path, "direction") + ": expected \"rising\", \"falling\" or \"either\", got \"" + d + "\"");
}

int DerivativeOf(const Json& m, const std::string& path) {
  const Json* v = Find(m, "derivative");
  if (v == nullptr) return 0;
  if (!v->is_number_integer() || v->get<long long>() < 0 || v->get<long long>() > 2) {
    FailType(*v, Member(path, "derivative"), "0, 1 or 2");
  }
  return static_cast<int>(v->get<long long>());
}

solvers::MetricSpec MetricOf(const std::string& name, const Json& m, const std::string& path) {
  ExpectObject(m, path, "an object {\"kind\": ..., \"of\": ...}");
  CheckKeys(m, path, KeyNames(MetricKeys()));
  solvers::MetricSpec s;
  s.name = name;
  s.path = path;
  s.kind = KindOf(m, path);
  s.doc = OptionalString(m, "doc", path);
  s.unit = OptionalString(m, "unit", path, "1");
  if (s.kind != Kind::kExpression && s.kind != Kind::kResonance) {
    s.of = ExpectString(Require(m, "of", path), Member(path, "of"), "an output name");
  }
  s.derivative = DerivativeOf(m, path);
  s.direction = DirectionOf(m, path);
  if (const Json* scale = Find(m, "scale")) {
    if (!scale->is_number()) FailType(*scale, Member(path, "scale"), "a number");
    s.scale = scale->get<double>();
  }
  s.at = Text(m, "at", path);
  s.from = Text(m, "from", path);
  s.to = Text(m, "to", path);
  s.level = Text(m, "level", path);
  s.since = Text(m, "since", path);
  s.value = Text(m, "value", path);
  s.max_zeta = Text(m, "max_zeta", path);
  s.f_min = Text(m, "f_min", path);
  s.min = Text(m, "min", path);
  s.max = Text(m, "max", path);
  return s;
}

/// "p_brake1:bar" -> ("p_brake1", "bar"); no unit: SI ("1").
std::pair<std::string, std::string> ColumnOf(const Json& v, const std::string& path) {
  const std::string text = ExpectString(v, path, "\"column\" or \"column:unit\"");
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return {text, "1"};
  return {text.substr(0, colon), text.substr(colon + 1)};
}

}  // namespace

std::vector<std::string> MetricKindNames() {
  std::vector<std::string> names;
  for (const auto& [name, kind] : Kinds()) names.push_back(name);
  return names;
}

std::vector<std::string> MetricDirectionNames() {
  std::vector<std::string> names;
  for (const auto& [name, sign] : Directions()) names.push_back(name);
  return names;
}

std::vector<solvers::MetricSpec> LoadMetricSpecs(const Json& root) {
  std::vector<solvers::MetricSpec> out;
  const Json& metrics = OptionalObject(root, "metrics", "", "an object {name: {\"kind\": ..., ...}}");
  for (const auto& [name, m] : metrics.items()) {
    if (m.is_null()) continue;
    out.push_back(MetricOf(name, m, Member("metrics", name)));
  }
  return out;
}

solvers::ReportSpec LoadReportSpec(const Json& root) {
  solvers::ReportSpec r;
  const Json& rep = OptionalObject(root, "report", "", "an object {\"title\": ..., \"plots\": [...]}");
  CheckKeys(rep, "report", KeyNames(ReportKeys()));
  r.title = OptionalString(rep, "title", "report");
  const Json* plots = Find(rep, "plots");
  if (plots == nullptr) return r;
  ExpectArray(*plots, "report.plots");
  for (size_t i = 0; i < plots->size(); ++i) {
    const std::string path = Element("report.plots", i);
    const Json& p = ExpectObject((*plots)[i], path, "an object {\"title\": ..., \"y\": [\"column:unit\", ...]}");
    CheckKeys(p, path, KeyNames(PlotKeys()));
    solvers::PlotSpec plot;
    plot.title = OptionalString(p, "title", path);
    const Json& y = ExpectArray(Require(p, "y", path), Member(path, "y"));
    for (size_t k = 0; k < y.size(); ++k) plot.y.push_back(ColumnOf(y[k], Element(Member(path, "y"), k)));
    plot.from = Text(p, "from", path);
    plot.to = Text(p, "to", path);
    r.plots.push_back(plot);
  }
  return r;
}

}  // namespace hydromech::netlists
