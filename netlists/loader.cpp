#include "netlists/loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "core/units.hpp"
#include "netlists/expression.hpp"
#include "netlists/metric_specs.hpp"
#include "netlists/json_access.hpp"
#include "netlists/netlist_keys.hpp"

namespace hydromech::netlists {

using core::InputError;

namespace {

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}


/// A scope of named parameter values (netlist level, or one subcircuit instance).
class Scope {
 public:
  explicit Scope(const Scope* parent = nullptr) : parent_(parent) {}
  std::optional<core::Quantity> Find(const std::string& name) const {
    if (auto it = values_.find(name); it != values_.end()) return it->second;
    return parent_ ? parent_->Find(name) : std::nullopt;
  }
  void Set(const std::string& name, core::Quantity q) { values_[name] = q; }
  const std::map<std::string, core::Quantity>& values() const { return values_; }
  /// Text parameters ("seal_friction": "tanh"): a component's text parameter may name one.
  std::optional<std::string> FindText(const std::string& name) const {
    if (auto it = texts_.find(name); it != texts_.end()) return it->second;
    return parent_ ? parent_->FindText(name) : std::nullopt;
  }
  void SetText(const std::string& name, const std::string& text) { texts_[name] = text; }

 private:
  const Scope* parent_;
  std::map<std::string, core::Quantity> values_;
  std::map<std::string, std::string> texts_;
};

/// A word such as "tanh" or "stick-slip" (letters, digits, '_' and '-', starting with a letter):
/// the form a text parameter's value takes.
bool IsWord(const Json& v) {
  if (!v.is_string()) return false;
  const std::string& s = v.get_ref<const std::string&>();
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

/// A text parameter's value: a word that is neither a quantity nor a parameter's name
/// ("seal_friction": "tanh"; in a subcircuit, its default decides).
bool IsTextValue(const Json& v, const Scope& scope) {
  if (!IsWord(v)) return false;
  const std::string& s = v.get_ref<const std::string&>();
  if (scope.Find(s) || scope.FindText(s)) return false;
  try {
    core::ParseQuantity(s);
    return false;
  } catch (const InputError&) {
    return true;
  }
}

/// A quantity string ("145 bar") or an expression over parameters ("PS*0.82").
core::Quantity EvaluateString(const std::string& s, const std::string& path, const Scope& scope) {
  try {
    return core::ParseQuantity(s);
  } catch (const InputError& quantity_error) {
    // Not a quantity: an expression over parameters, if it names any.
    bool names_something = false;
    for (char c : s) names_something |= std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
    const bool starts_numeric = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.');
    try {
      if (names_something) return EvaluateExpression(s, [&](const std::string& n) { return scope.Find(n); });
    } catch (const InputError& e) {
      if (starts_numeric) throw InputError(path + ": " + quantity_error.what());
      throw InputError(path + ": " + e.what());
    }
    throw InputError(path + ": " + quantity_error.what());
  }
}

/// A number, a quantity string or an expression; always finite.
core::Quantity EvaluateValue(const Json& v, const std::string& path, const Scope& scope) {
  core::Quantity q;
  if (v.is_number()) {
    q.si = v.get<double>();
  } else if (v.is_string()) {
    q = EvaluateString(v.get<std::string>(), path, scope);
  } else {
    FailType(v, path, "a number or quantity");
  }
  if (!std::isfinite(q.si)) throw InputError(path + ": expected a finite value, got " + Describe(v) + " = " + FormatNumber(q.si));
  return q;
}

double RealValue(const Json& v, const std::string& path, const Scope& scope, const std::string& unit) {
  const core::Quantity q = EvaluateValue(v, path, scope);
  if (unit.empty()) return q.si;  // a signal value: any dimension, in SI
  core::Unit target;
  try {
    target = core::ParseUnit(unit);
  } catch (const InputError& e) {
    throw InputError(path + ": internal: declared unit: " + e.what());
  }
  try {
    return core::ToSi(q, target, v.is_string() ? v.get<std::string>() : std::string());
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

core::Table TableValue(const Json& v, const std::string& path, const Scope& scope) {
  ExpectArray(v, path, "an array of rows like [[0, 1], [2, 3]]");
  core::Table t;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string rp = Element(path, i);
    ExpectArray(v[i], rp, "a row [t, y]");
    std::vector<double> row;
    for (size_t k = 0; k < v[i].size(); ++k) row.push_back(RealValue(v[i][k], Element(rp, k), scope, ""));
    t.push_back(std::move(row));
  }
  return t;
}

void CheckFluid(const core::Fluid& f, const std::string& path) {
  if (f.rho <= 0.0 || f.nu <= 0.0 || f.beta_l <= 0.0) throw InputError(path + ": rho, nu and beta_l must be positive");
  const auto require = [&](bool ok, const char* key, const char* what) {
    if (!ok) throw InputError(path + "." + key + ": " + what);
  };
  require(f.K0 > 0.0, "K0", "must be positive (bulk modulus at P = 0, 3.17)");
  require(std::isfinite(f.m), "m", "must be finite");
  require(f.R >= 0.0 && std::isfinite(f.R), "R", "must be >= 0 (air volume fraction at P0, 3.48)");
  require(f.gamma > 0.0, "gamma", "must be positive");
  require(f.P0 > 0.0, "P0", "must be positive (absolute atmospheric pressure)");
  require(f.T > 0.0, "T", "must be an absolute temperature > 0 K");
  require(f.T0 > 0.0, "T0", "must be an absolute temperature > 0 K");
  require(std::isfinite(f.lambda), "lambda", "must be finite");
}

/// One of the names of `choices`, mapped to its value.
template <typename E>
E ChoiceValue(const Json& v, const std::string& path, const std::vector<std::pair<const char*, E>>& choices) {
  std::string names;
  for (size_t k = 0; k < choices.size(); ++k) {
    if (v.is_string() && v.get<std::string>() == choices[k].first) return choices[k].second;
    names += std::string(k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  }
  FailType(v, path, names);
}

core::Fluid ParseFluid(const std::string& name, const Json& j, const std::string& path, const Scope& scope) {
  ExpectObject(j, path, "an object {rho, nu, ...}");
  std::set<std::string> keys = KeyNames(FluidTextKeys());
  for (const FluidKey& k : FluidRealKeys()) keys.insert(k.key);
  CheckKeys(j, path, keys);
  core::Fluid f;
  f.name = name;
  for (const FluidKey& k : FluidRealKeys()) {
    if (const Json* v = Find(j, k.key)) f.*k.member = RealValue(*v, path + "." + k.key, scope, k.unit);
  }
  if (Find(j, "K0") == nullptr) f.K0 = f.beta_l;
  if (const Json* v = Find(j, "liquid")) f.liquid = ChoiceValue(*v, path + ".liquid", LiquidModels());
  if (const Json* v = Find(j, "air")) f.air = ChoiceValue(*v, path + ".air", AirModels());
  CheckFluid(f, path);
  return f;
}

struct Builder {
  const core::Registry& registry;
  std::string base_dir;
  std::map<std::string, std::shared_ptr<const core::Fluid>> fluids;  // one object per fluid, shared by its users
  std::map<std::string, Json> subcircuits;  // name -> definition
  std::vector<core::InstanceSpec> instances;
  core::NameIndex by_name;                            // instance indices by name, once all are in
  std::map<std::string, std::string> exposed;        // "cal.p" -> "cal.piston.a"
  // The connections as written, flattened: connection c names port_names[first .. first + count)
  // and is element `index` of the connection list lists[list] ("connections", a subcircuit's).
  struct RawConnection {
    size_t first;
    int count, list;
    size_t index;
  };
  std::vector<RawConnection> connections;
  std::vector<std::string> port_names, lists;
  std::string ConnectionPath(const RawConnection& c) const { return Element(lists[c.list], c.index); }
  std::vector<std::string> chain;                     // the subcircuit types being expanded, outermost first

  const std::shared_ptr<const core::Fluid>& FluidFor(const std::string& name, const std::string& path) const {
    if (name.empty()) {
      if (fluids.size() == 1) return fluids.begin()->second;
      if (fluids.empty()) return core::DefaultFluid();
      throw InputError(path + ": several fluids are defined; say which with \"fluid\"");
    }
    auto it = fluids.find(name);
    if (it == fluids.end()) throw InputError(path + ".fluid: no fluid named '" + name + "' in \"fluids\"");
    return it->second;
  }

  void AddCircuit(const Json& circuit, const std::string& path, const std::string& prefix, const Scope& scope,
                  double count, const std::string& fluid) {
    const std::string comps_path = Member(path, "components");
    const Json& comps = Require(circuit, "components", path);
    ExpectObject(comps, comps_path, "an object {name: {type, params}}");
    for (const auto& [name, comp] : comps.items()) {
      AddComponent(name, comp, Member(comps_path, name), prefix, scope, count, fluid);
    }
    if (const Json* conns = Find(circuit, "connections")) AddConnections(*conns, Member(path, "connections"), prefix);
  }

  /// The netlist's own circuit: as AddCircuit, each component's JSON freed once it is an
  /// instance (the document and the instances are not held in full at the same time).
  void AddTopCircuit(Json& root, const Scope& scope) {
    const Json& comps = Require(root, "components", "");
    ExpectObject(comps, "components", "an object {name: {type, params}}");
    for (auto& member : root["components"].items()) {
      AddTopComponent(member.key(), member.value(), scope);
      member.value() = nullptr;
    }
    if (const Json* conns = Find(root, "connections")) AddConnections(*conns, "connections", "");
    root.erase("components");
    root.erase("connections");
  }
  void AddTopComponent(const std::string& name, const Json& comp, const Scope& scope) {
    AddComponent(name, comp, Member("components", name), "", scope, 1.0, "");
  }

  void AddComponent(const std::string& name, const Json& comp, const std::string& cpath, const std::string& prefix,
                    const Scope& scope, double count, const std::string& fluid) {
    if (name.empty() || name.find('.') != std::string::npos) {
      throw InputError(cpath + ": instance names must be non-empty and contain no '.'");
    }
    ExpectObject(comp, cpath, "an object with \"type\"");
    static const std::set<std::string> kKeys = KeyNames(ComponentKeys());  // once, not per instance
    CheckKeys(comp, cpath, kKeys);
    const std::string type = ExpectString(Require(comp, "type", cpath), cpath + ".type");
    const double n = Multiplicity(comp, cpath, scope, count);
    const Json& params = OptionalObject(comp, "params", cpath);
    const std::string full = prefix + name;
    const Json* fluid_json = Find(comp, "fluid");
    const std::string fluid_name = fluid_json ? ExpectString(*fluid_json, cpath + ".fluid", "the name of a fluid") : fluid;
    if (auto sub = subcircuits.find(type); sub != subcircuits.end()) {
      AddSubcircuit(sub->second, type, params, cpath, full, scope, n, fluid_name);
      return;
    }
    const core::Registry::Entry* entry = registry.Find(type);
    if (entry == nullptr) {
      std::vector<std::string> known;
      for (const auto& [name, e] : registry.entries()) known.push_back(name);
      for (const auto& [name, def] : subcircuits) known.push_back(name);
      throw InputError(cpath + ".type: unknown component type \"" + type + "\"" + core::DidYouMean(type, known) +
                       " (hydromech components lists the types)");
    }
    if (instances.size() >= kMaxInstances) {
      throw InputError(cpath + ": more than " + std::to_string(kMaxInstances) +
                       " component instances after flattening the subcircuits");
    }
    const core::Declaration& decl = *entry->declaration;
    const core::GivenValues given = GivenValuesOf(decl, params, cpath, scope);
    core::Parameters p =
        core::BuildParameters(decl, full, cpath, given, decl.uses_fluid ? FluidFor(fluid_name, cpath) : core::DefaultFluid());
    instances.push_back(core::InstanceSpec{entry->create(p), n});
  }

  /// The enclosing multiplicity times the instance's "count" (a whole number, bounded).
  static double Multiplicity(const Json& comp, const std::string& cpath, const Scope& scope, double count) {
    const Json* count_json = Find(comp, "count");
    if (count_json == nullptr) return count;
    const double c = RealValue(*count_json, cpath + ".count", scope, "1");
    const std::string limit = std::to_string(static_cast<long long>(kMaxCount));
    if (!(c >= 1.0 && c <= kMaxCount) || c != std::floor(c)) {
      throw InputError(cpath + ".count: expected a whole number from 1 to " + limit + ", got " + FormatNumber(c));
    }
    if (count * c > kMaxCount) {
      throw InputError(cpath + ".count: the multiplicity " + FormatNumber(count * c) +
                       " (this count times the counts of the enclosing subcircuit instances) exceeds " + limit);
    }
    return count * c;
  }

  static core::GivenValues GivenValuesOf(const core::Declaration& decl, const Json& params, const std::string& cpath,
                                         const Scope& scope) {
    core::GivenValues given;
    for (const auto& [pname, pval] : params.items()) {
      const std::string ppath = cpath + ".params." + pname;
      const core::ParamDecl* d = nullptr;
      for (const core::ParamDecl& candidate : decl.params) {
        if (candidate.name == pname) d = &candidate;
      }
      if (d == nullptr) {
        given.reals[pname] = 0.0;  // BuildParameters names the unknown parameter
        continue;
      }
      switch (d->kind) {
        case core::ParamKind::kReal:
        case core::ParamKind::kInteger: given.reals[pname] = RealValue(pval, ppath, scope, d->unit); break;
        case core::ParamKind::kText: {
          const std::string text = ExpectString(pval, ppath);
          given.texts[pname] = scope.FindText(text).value_or(text);  // a text parameter's name, or the text
          break;
        }
        case core::ParamKind::kTable: given.tables[pname] = TableValue(pval, ppath, scope); break;
      }
    }
    return given;
  }

  void AddConnections(const Json& conns, const std::string& cp, const std::string& prefix) {
    ExpectConnectionList(conns, cp);  // each connection is checked as it is added
    const int list = AddList(cp);
    for (size_t i = 0; i < conns.size(); ++i) AddConnection(conns[i], list, i, prefix);
  }
  int AddList(const std::string& cp) {
    lists.push_back(cp);
    return static_cast<int>(lists.size()) - 1;
  }
  /// Element i of connection list `list`, checked (CheckConnection).
  void AddConnection(const Json& conn, int list, size_t i, const std::string& prefix) {
    CheckConnection(conn, Element(lists[list], i));
    connections.push_back({port_names.size(), static_cast<int>(conn.size()), list, i});
    for (const Json& port : conn) port_names.push_back(prefix + port.get<std::string>());
  }

  /// A subcircuit may not contain itself, directly or through others, and nests at most kMaxSubcircuitDepth deep.
  void EnterSubcircuit(const std::string& type, const std::string& cpath) {
    const bool cycle = std::find(chain.begin(), chain.end(), type) != chain.end();
    chain.push_back(type);
    if (!cycle && chain.size() <= static_cast<size_t>(kMaxSubcircuitDepth)) return;
    std::string shown;
    for (const std::string& t : chain) shown += (shown.empty() ? "" : " -> ") + t;
    if (cycle) throw InputError(cpath + ".type: subcircuit " + type + " contains itself (" + shown + ")");
    throw InputError(cpath + ".type: subcircuits nested deeper than " + std::to_string(kMaxSubcircuitDepth) +
                     " levels (" + shown + ")");
  }

  void AddSubcircuit(const Json& def, const std::string& type, const Json& params, const std::string& cpath,
                     const std::string& full, const Scope& parent_scope, double count, const std::string& fluid) {
    EnterSubcircuit(type, cpath);
    const std::string sp = "subcircuits." + type;
    // Parameters: the definition's defaults (in its own scope), overridden by the instance's values
    // (evaluated in the parent scope).
    Scope scope(nullptr);
    const Json& defaults = OptionalObject(def, "parameters", sp, "an object {name: default}");
    for (const auto& [pname, pval] : params.items()) {
      if (!defaults.contains(pname)) {
        std::string names;
        std::vector<std::string> known;
        for (const auto& [k, v] : defaults.items()) names += " " + k, known.push_back(k);
        throw InputError(cpath + ".params." + pname + ": subcircuit " + type + " has no parameter '" + pname + "'" +
                         core::DidYouMean(pname, known) + " (it has:" + names + ")");
      }
      if (IsTextValue(defaults[pname], scope)) {
        const std::string text = ExpectString(pval, cpath + ".params." + pname, "a text (the default is one)");
        scope.SetText(pname, parent_scope.FindText(text).value_or(text));
        continue;
      }
      scope.Set(pname, EvaluateValue(pval, cpath + ".params." + pname, parent_scope));
    }
    for (const auto& [pname, pval] : defaults.items()) {
      if (params.contains(pname)) continue;
      if (IsTextValue(pval, scope)) {
        scope.SetText(pname, pval.get<std::string>());
        continue;
      }
      scope.Set(pname, EvaluateValue(pval, sp + ".parameters." + pname, scope));
    }
    AddCircuit(def, sp + "(" + full + ")", full + ".", scope, count, fluid);
    const Json& ports = OptionalObject(def, "ports", sp, "an object {port: \"instance.port\"}");
    for (const auto& [pname, inner] : ports.items()) {
      exposed[full + "." + pname] = full + "." + ExpectString(inner, sp + ".ports." + pname, "\"instance.port\"");
    }
    chain.pop_back();
  }

  std::string ResolveExposed(std::string port) const {
    for (int guard = 0; guard < 64; ++guard) {
      auto it = exposed.find(port);
      if (it == exposed.end()) return port;
      port = it->second;
    }
    return port;
  }

  /// The k-th port of a connection: its instance and port (the JSON path is made on failure only).
  core::PortRef Resolve(const RawConnection& raw, int k) const {
    const std::string& full_in = port_names[raw.first + k];
    const std::string full = ResolveExposed(full_in);
    const auto path = [&] { return Element(ConnectionPath(raw), k); };
    const size_t dot = full.rfind('.');
    if (dot == std::string::npos) throw InputError(path() + ": expected \"instance.port\", got \"" + full_in + "\"");
    const std::string inst = full.substr(0, dot), port = full.substr(dot + 1);
    const int found = by_name.Find(instances, inst);
    if (found < 0) {
      std::string names;
      std::vector<std::string> known;
      for (int i : by_name.Sorted()) known.push_back(instances[i].component->name());
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError(path() + ": no component named '" + inst + "'" + core::DidYouMean(inst, known) +
                       " (components: " + names + ")");
    }
    const core::ComponentBase& c = *instances[found].component;
    for (int p = 0; p < c.num_ports(); ++p) {
      if (c.declaration().ports[p].name == port) return core::PortRef{found, p};
    }
    std::string names;
    std::vector<std::string> known;
    for (const core::PortDecl& pd : c.declaration().ports) names += " " + pd.name, known.push_back(pd.name);
    throw InputError(path() + ": " + c.declaration().type + " '" + inst + "' has no port '" + port + "'" +
                     core::DidYouMean(port, known) + " (ports:" + names + ")");
  }
};


/// --set VALUE: JSON when it parses as JSON, else a quantity string such as 150bar.
Json OverrideValue(const Override& o) {
  try {
    return ParseJson(o.value, "--set " + o.name);
  } catch (const InputError&) {
    return Json(o.value);
  }
}

void ApplyOverrides(Json& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    const Json value = OverrideValue(o);
    const std::string where = "--set " + o.name;
    const size_t dot = o.name.find('.');
    const Json* params = Find(root, "parameters");
    if (dot == std::string::npos) {
      if (params == nullptr || Find(*params, o.name) == nullptr) {
        std::string names;
        std::vector<std::string> known;
        if (params != nullptr && params->is_object()) {
          for (const auto& [k, v] : params->items()) names += " " + k, known.push_back(k);
        }
        throw InputError(where + ": the netlist has no parameter '" + o.name + "'" + core::DidYouMean(o.name, known) +
                         " (parameters:" + names + "; a component parameter is instance.name)");
      }
      root["parameters"][o.name] = value;
      continue;
    }
    const std::string inst = o.name.substr(0, dot), param = o.name.substr(dot + 1);
    const Json* comps = Find(root, "components");
    if (comps == nullptr || Find(*comps, inst) == nullptr) {
      std::vector<std::string> known;
      if (comps != nullptr && comps->is_object()) {
        for (const auto& [k, v] : comps->items()) known.push_back(k);
      }
      throw InputError(where + ": no component named '" + inst + "'" + core::DidYouMean(inst, known));
    }
    Json& comp = root["components"][inst];
    ExpectObject(comp, where + ": components." + inst, "an object with \"type\"");
    if (param == "count") {
      comp["count"] = value;
      continue;
    }
    Json& comp_params = comp["params"];
    if (!comp_params.is_null()) ExpectObject(comp_params, where + ": components." + inst + ".params");
    comp_params[param] = value;
  }
}

/// One netlist file in a chain of "extends": its path as written and as compared.
struct ExtendsLink {
  std::string shown;
  std::string canonical;
};

ExtendsLink LinkOf(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path c = std::filesystem::weakly_canonical(path, ec);
  return ExtendsLink{path.lexically_normal().string(), ec ? path.lexically_normal().string() : c.string()};
}

std::string Shown(const std::vector<ExtendsLink>& chain) {
  std::string s;
  for (const ExtendsLink& l : chain) s += (s.empty() ? "" : " -> ") + l.shown;
  return s;
}

/// Appends the base to the chain; a file that extends itself (through others) or a chain
/// deeper than kMaxExtendsDepth is an error naming the chain.
void EnterExtends(std::vector<ExtendsLink>& chain, const std::filesystem::path& path, const std::string& where) {
  const ExtendsLink link = LinkOf(path);
  bool cycle = false;
  for (const ExtendsLink& l : chain) cycle |= l.canonical == link.canonical;
  chain.push_back(link);
  if (cycle) throw InputError(where + "extends: a cycle of netlists extending each other (" + Shown(chain) + ")");
  if (chain.size() > static_cast<size_t>(kMaxExtendsDepth) + 1) {
    throw InputError(where + "extends: nested deeper than " + std::to_string(kMaxExtendsDepth) + " levels (" +
                     Shown(chain) + ")");
  }
}

/// The keys that "extends" merges must have the types the merge expects. prefix: "" for
/// the top netlist, "<file>: " for a base.
void CheckMergeable(const Json& doc, const std::string& prefix) {
  for (const char* key : {"parameters", "fluids", "subcircuits", "simulation", "components"}) {
    if (const Json* v = Find(doc, key)) ExpectObject(*v, prefix + key);
  }
  if (const Json* c = Find(doc, "connections")) CheckConnectionList(*c, prefix + "connections");
  if (const Json* d = Find(doc, "disconnect")) {
    ExpectArray(*d, prefix + "disconnect", "a list of \"instance.port\"");
    for (size_t i = 0; i < d->size(); ++i) ExpectString((*d)[i], Element(prefix + "disconnect", i), "\"instance.port\"");
  }
}

/// "disconnect": ports taken out of the base's nodes, so that an element can be
/// inserted between them (a pipe between the valve block and the stand).
void ApplyDisconnect(const Json& ports, Json& conns, const std::string& where) {
  for (const Json& port : ports) {
    bool found = false;
    Json kept = Json::array();
    for (const Json& c : conns) {
      Json node = Json::array();
      for (const Json& q : c) {
        if (q == port) {
          found = true;
        } else {
          node.push_back(q);
        }
      }
      if (node.size() > 1) kept.push_back(node);
    }
    if (!found) throw InputError(where + "disconnect: " + Describe(port) + " is not connected in the base netlist");
    conns = kept;
  }
}

/// Removes the ports of instance `name` from the connections.
void RemovePortsOf(const std::string& name, Json& conns) {
  Json kept = Json::array();
  for (const Json& c : conns) {
    Json node = Json::array();
    for (const Json& port : c) {
      if (port.get<std::string>().rfind(name + ".", 0) != 0) node.push_back(port);
    }
    if (node.size() > 1) kept.push_back(node);
  }
  conns = kept;
}

/// A component entry replaces the base's or, without a new "type", merges into it (params key by key);
/// null deletes the base's component and its ports.
void MergeComponents(const Json& derived, Json& merged, Json& conns, const std::string& where) {
  Json& comps = merged["components"];
  if (comps.is_null()) comps = Json::object();
  for (const auto& [name, comp] : derived.items()) {
    if (comp.is_null()) {
      if (!comps.contains(name)) {
        throw InputError(where + "components." + name + ": null deletes a component of the base, but it has none named '" +
                         name + "'");
      }
      comps.erase(name);
      RemovePortsOf(name, conns);
      continue;
    }
    Json* base = comps.contains(name) ? &comps[name] : nullptr;
    const Json* type = Find(comp, "type");
    if (base == nullptr || !base->is_object() || !comp.is_object() || (type && *type != base->value("type", Json()))) {
      comps[name] = comp;
      continue;
    }
    for (const auto& [k, v] : comp.items()) {
      Json& target = (*base)[k];
      if (k == "params" && v.is_object() && (target.is_object() || target.is_null())) {
        for (const auto& [pk, pv] : v.items()) target[pk] = pv;
      } else {
        target = v;
      }
    }
  }
}

/// A connection that names a port already connected in the base joins that node.
void JoinConnections(const Json& derived, Json& conns) {
  for (const Json& c : derived) {
    Json node = c;
    Json rest = Json::array();
    for (const Json& old : conns) {
      bool shares = false;
      for (const Json& port : old) {
        for (const Json& q : c) shares |= port == q;
      }
      if (!shares) {
        rest.push_back(old);
        continue;
      }
      for (const Json& port : old) {
        bool dup = false;
        for (const Json& q : node) dup |= port == q;
        if (!dup) node.push_back(port);
      }
    }
    rest.push_back(node);
    conns = rest;
  }
}

Json ResolveExtends(Json root, const std::string& base_dir, std::vector<ExtendsLink>& chain);

/// The base netlist of root["extends"], itself resolved, its subcircuit files made absolute.
Json LoadBase(const Json& root, const std::string& base_dir, std::vector<ExtendsLink>& chain, const std::string& where) {
  const std::string rel = ExpectString(Require(root, "extends", ""), where + "extends", "the path of a netlist");
  const std::filesystem::path path = (std::filesystem::path(base_dir) / rel).lexically_normal();
  EnterExtends(chain, path, where);
  const std::string dir = path.parent_path().string();
  Json base = ParseJson(ReadFile(path.string(), where + "extends"), path.string());
  if (!base.is_object()) throw InputError(path.string() + ": the netlist must be a JSON object");
  base = ResolveExtends(std::move(base), dir.empty() ? "." : dir, chain);
  chain.pop_back();
  CheckMergeable(base, path.string() + ": ");
  if (base.contains("subcircuits")) {
    for (auto& [name, def] : base["subcircuits"].items()) {
      if (def.is_string()) {
        def = std::filesystem::absolute(std::filesystem::path(dir) / def.get<std::string>()).lexically_normal().string();
      }
    }
  }
  return base;
}

/// "extends": a netlist that starts from another and changes parts of it.
/// Parameters, fluids, subcircuits and simulation keys override; a component
/// entry replaces the base's (or, without a new "type", merges its params);
/// null deletes a component and its ports from the connections; a connection
/// that names a port already connected in the base joins that node; outputs
/// replace the base's. chain: the netlists being resolved, outermost first.
Json ResolveExtends(Json root, const std::string& base_dir, std::vector<ExtendsLink>& chain) {
  const std::string where = chain.size() > 1 ? chain.back().shown + ": " : "";
  if (!root.contains("extends")) {
    if (root.is_object() && root.contains("disconnect")) {
      throw InputError(where + "disconnect: takes ports out of a base netlist's nodes; this netlist has no \"extends\"");
    }
    return root;
  }
  CheckMergeable(root, where);
  Json merged = LoadBase(root, base_dir, chain, where);
  merged.erase("extends");
  merged.erase("disconnect");
  for (const char* key : {"name", "description", "notes", "outputs", "report"}) {
    if (root.contains(key)) merged[key] = root[key];
  }
  for (const char* key : {"parameters", "fluids", "subcircuits", "simulation", "metrics"}) {
    if (!root.contains(key)) continue;
    Json& target = merged[key];
    if (target.is_null()) target = Json::object();
    for (const auto& [k, v] : root[key].items()) target[k] = v;
  }
  // A copy, not a reference into merged: inserting a key into an ordered_json may move its members.
  Json conns = merged.contains("connections") ? merged["connections"] : Json::array();
  if (root.contains("disconnect")) ApplyDisconnect(root["disconnect"], conns, where);
  if (root.contains("components")) MergeComponents(root["components"], merged, conns, where);
  if (root.contains("connections")) JoinConnections(root["connections"], conns);
  merged["connections"] = std::move(conns);
  return merged;
}

void LoadParameters(const Json& root, Scope& top) {
  const Json& params = OptionalObject(root, "parameters", "", "an object {name: value}");
  for (const auto& [name, value] : params.items()) {
    if (IsTextValue(value, top)) {  // "seal_friction": "tanh"
      top.SetText(name, value.get<std::string>());
      continue;
    }
    top.Set(name, EvaluateValue(value, "parameters." + name, top));
  }
}

void LoadFluids(const Json& root, const Scope& top, std::map<std::string, std::shared_ptr<const core::Fluid>>& fluids) {
  const Json& defs = OptionalObject(root, "fluids", "", "an object {name: {rho, nu, ...}}");
  for (const auto& [name, f] : defs.items()) {
    fluids[name] = std::make_shared<const core::Fluid>(ParseFluid(name, f, "fluids." + name, top));
  }
}

void LoadSubcircuits(const Json& root, const std::string& base_dir, std::map<std::string, Json>& subcircuits) {
  const Json& defs = OptionalObject(root, "subcircuits", "", "an object {type name: definition or file}");
  for (const auto& [name, def] : defs.items()) {
    const std::string sp = "subcircuits." + name;
    if (def.is_string()) {
      // A library file, relative to this netlist.
      const std::string file = (std::filesystem::path(base_dir) / def.get<std::string>()).string();
      Json sub = ParseJson(ReadFile(file, sp), file);
      if (!sub.is_object()) throw InputError(file + ": a subcircuit must be a JSON object");
      subcircuits[name] = std::move(sub);
    } else if (def.is_object()) {
      subcircuits[name] = def;
    } else {
      FailType(def, sp, "an object or the path of a subcircuit file");
    }
    CheckKeys(subcircuits[name], sp, KeyNames(SubcircuitKeys()));
  }
}

/// Nodes: the connections, with the exposed ports of subcircuits resolved to their inner port.
/// A port in two connections of a subcircuit boundary merges them; at one level it is an error
/// (the network reports it). Connections that share a port merge when one of them reaches it
/// through an exposed port (a subcircuit's "T" joined outside to the ports "T" meets inside).
std::vector<core::ConnectionSpec> NodesOf(const Builder& b) {
  std::vector<core::ConnectionSpec> conns;
  conns.reserve(b.connections.size());
  for (const Builder::RawConnection& raw : b.connections) {
    core::ConnectionSpec spec;
    spec.path = b.ConnectionPath(raw);
    spec.ports.reserve(raw.count);
    for (int k = 0; k < raw.count; ++k) spec.ports.push_back(b.Resolve(raw, k));
    conns.push_back(std::move(spec));
  }
  // Union-find over the connections: two that share a port some connection names through
  // an exposed port are one node; a port shared otherwise stays for the network to report.
  std::set<std::pair<int, int>> via_exposed;
  for (size_t c = 0; c < conns.size(); ++c) {
    const Builder::RawConnection& raw = b.connections[c];
    for (int k = 0; k < raw.count; ++k) {
      const std::string& name = b.port_names[raw.first + k];
      if (b.ResolveExposed(name) != name) via_exposed.insert({conns[c].ports[k].instance, conns[c].ports[k].port});
    }
  }
  if (via_exposed.empty()) return conns;  // no subcircuit port: every connection is a node
  std::vector<size_t> parent(conns.size());
  for (size_t c = 0; c < conns.size(); ++c) parent[c] = c;
  const auto root = [&](size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  std::map<std::pair<int, int>, size_t> first_at;
  for (size_t c = 0; c < conns.size(); ++c) {
    for (const core::PortRef& r : conns[c].ports) {
      const auto key = std::pair{r.instance, r.port};
      const auto [it, fresh] = first_at.emplace(key, c);
      if (!fresh && via_exposed.count(key)) parent[root(c)] = root(it->second);
    }
  }
  std::vector<core::ConnectionSpec> merged;
  std::map<size_t, size_t> slot;  // root connection -> index in merged
  for (size_t c = 0; c < conns.size(); ++c) {
    const auto [it, fresh] = slot.emplace(root(c), merged.size());
    if (fresh) {
      merged.push_back(std::move(conns[c]));
      continue;
    }
    core::ConnectionSpec& node = merged[it->second];
    for (const core::PortRef& r : conns[c].ports) {
      bool dup = false;
      for (const core::PortRef& q : node.ports) dup |= q.instance == r.instance && q.port == r.port;
      if (!dup || !via_exposed.count({r.instance, r.port})) node.ports.push_back(r);
    }
  }
  return merged;
}

/// The "simulation" block, key by key from solvers::SimulationOptionTable().
solvers::SimulationOptions LoadSimulation(const Json& root, const Scope& top) {
  using Kind = solvers::SimulationOption::Kind;
  solvers::SimulationOptions sim;
  const Json* s = Find(root, "simulation");
  if (s == nullptr) return sim;
  ExpectObject(*s, "simulation");
  std::set<std::string> keys;
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) keys.insert(o.key);
  CheckKeys(*s, "simulation", keys);
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) {
    const Json* v = Find(*s, o.key);
    if (v == nullptr) continue;
    const std::string where = std::string("simulation.") + o.key;
    if (o.kind == Kind::kReal) solvers::SetReal(sim, o, RealValue(*v, where, top, o.unit), where);
    if (o.kind == Kind::kSwitch) sim.*o.on = ExpectBool(*v, where);
    if (o.kind == Kind::kInit) {
      if (!v->is_string()) FailType(*v, where, "\"steady\" or \"given\"");
      solvers::SetInit(sim, v->get<std::string>(), where);
    }
  }
  solvers::Validate(sim);
  return sim;
}

std::vector<OutputSpec> LoadOutputs(const Json& root, const Scope& top, const core::Network& network) {
  std::vector<OutputSpec> outputs;
  const Json* o = Find(root, "outputs");
  if (o == nullptr) {
    for (const std::string& v : network.variable_names()) outputs.push_back({v, v});
    return outputs;
  }
  if (o->is_string() && o->get<std::string>() == "all") {
    for (const std::string& v : network.variable_names()) outputs.push_back({v, v});
    return outputs;
  }
  if (!o->is_array()) throw InputError("outputs: expected \"all\" or an array of output names");
  if (o->empty()) throw InputError("outputs: empty (leave it out or write \"all\" for every unknown)");
  for (size_t i = 0; i < o->size(); ++i) {
    const Json& item = (*o)[i];
    const std::string op = Element("outputs", i);
    OutputSpec spec;
    const Json* var = Find(item, "var");
    if (item.is_string()) {
      spec.name = spec.variable = item.get<std::string>();
    } else if (var != nullptr && var->is_string()) {
      CheckKeys(item, op, KeyNames(OutputKeys()));
      spec.variable = var->get<std::string>();
      if (const Json* scale = Find(item, "scale")) spec.scale = RealValue(*scale, op + ".scale", top, "");
      spec.name = OptionalString(item, "name", op, spec.variable);
      spec.unit = OptionalString(item, "unit", op, "");
    } else {
      throw InputError(op + ": expected \"instance.variable\" or {\"name\": alias, \"var\": \"instance.variable\", \"scale\": factor, \"unit\": \"bar\"}");
    }
    outputs.push_back(spec);
  }
  return outputs;
}

/// "der(NAME)" -> (NAME, true); anything else as it is.
std::pair<std::string, bool> SplitDerivative(const std::string& name) {
  const bool der = name.size() > 5 && name.rfind("der(", 0) == 0 && name.back() == ')';
  return der ? std::pair{name.substr(4, name.size() - 5), true} : std::pair{name, false};
}

/// Probes resolve against the flattened names; an exposed subcircuit port
/// ("stand.p") is translated to its inner port when the name does not resolve as is.
core::Network::Probe ProbeOf(const std::string& var, const core::Network& network, const Builder& b, size_t i) {
  const auto [body, der] = SplitDerivative(var);
  try {
    return network.FindProbe(body, der);
  } catch (const InputError& direct) {
    for (const auto& [outer, inner] : b.exposed) {
      if (body.rfind(outer, 0) != 0 || !(body.size() == outer.size() || body[outer.size()] == '.')) continue;
      try {
        return network.FindProbe(b.ResolveExposed(outer) + body.substr(outer.size()), der);
      } catch (const InputError&) {
      }
    }
    throw InputError(Element("outputs", i) + ": " + direct.what());
  }
}

}  // namespace

std::string ReadFile(const std::string& path, const std::string& what) {
  constexpr size_t kMaxFileBytes = size_t{64} << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(what + ": cannot read " + path + " (a directory)");
  if (std::filesystem::is_character_file(path, ec) || std::filesystem::is_block_file(path, ec)) {
    throw InputError(what + ": cannot read " + path + " (a device, not a file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot read " + path);
  std::string text;
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size <= kMaxFileBytes) text.reserve(size);
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) throw InputError(what + ": " + path + " is larger than 64 MiB");
  }
  return text;
}

void ApplyDisplayUnit(OutputSpec& spec, const std::string& si_unit, const std::string& where) {
  if (spec.unit.empty() || spec.unit == si_unit) {
    spec.unit = si_unit;
    return;
  }
  try {
    spec.scale /= core::DisplayScale(spec.unit, si_unit);
  } catch (const InputError& e) {
    throw InputError(where + ": " + spec.variable + " is in " + (si_unit.empty() ? "?" : si_unit) + ": " + e.what());
  }
}

core::Network::Probe FindOutputProbe(const core::Network& network, const std::string& name) {
  const auto [body, der] = SplitDerivative(name);
  return network.FindProbe(body, der);
}

Override ParseOverride(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + arg + ": expected NAME=VALUE");
  return Override{arg.substr(0, eq), arg.substr(eq + 1)};
}

namespace {

// The top level up to the components: the checks, "extends", the overrides, the
// parameters, fluids and subcircuits.
void Prepare(Json& root, const std::string& source, const std::vector<Override>& overrides, Scope& top, Builder& b) {
  if (!root.is_object()) throw InputError(source + ": the netlist must be a JSON object");
  if (root.contains("ports")) {
    throw InputError(source + ": ports: this is a subcircuit definition, not a netlist: name the file in a netlist's "
                              "\"subcircuits\" and give a component that type (docs/netlist-format.md)");
  }
  CheckKeys(root, "", KeyNames(NetlistKeys()));
  std::vector<ExtendsLink> chain{LinkOf(source)};
  root = ResolveExtends(std::move(root), b.base_dir, chain);
  ApplyOverrides(root, overrides);
  LoadParameters(root, top);
  LoadFluids(root, top, b.fluids);
  LoadSubcircuits(root, b.base_dir, b.subcircuits);
}

// The top level from the nodes on, once every instance and connection is in.
LoadedNetlist Finish(const Json& root, const Scope& top, Builder& b) {
  LoadedNetlist out;
  out.name = OptionalString(root, "name", "");
  out.description = OptionalString(root, "description", "");
  b.by_name = core::NameIndex(b.instances);  // after the last instance: what Resolve searches
  std::vector<core::ConnectionSpec> nodes = NodesOf(b);  // before the instances move into the network
  b.subcircuits.clear();
  b.connections = {};
  b.port_names = {};
  out.network = std::make_unique<core::Network>(std::move(b.instances), std::move(nodes), std::move(b.by_name));
  out.simulation = LoadSimulation(root, top);
  out.outputs = LoadOutputs(root, top, *out.network);
  for (size_t i = 0; i < out.outputs.size(); ++i) {
    out.probes.push_back(ProbeOf(out.outputs[i].variable, *out.network, b, i));
    ApplyDisplayUnit(out.outputs[i], out.network->ProbeUnit(out.probes.back()), Element("outputs", i) + ".unit");
  }
  out.parameters = top.values();
  out.metrics = LoadMetricSpecs(root);
  out.report = LoadReportSpec(root);
  return out;
}

LoadedNetlist LoadParsed(Json root, const std::string& source, const std::vector<Override>& overrides,
                         const core::Registry& registry, const std::string& base_dir) {
  Scope top;
  Builder b{registry, base_dir, {}, {}, {}, {}, {}, {}, {}};
  Prepare(root, source, overrides, top, b);
  b.AddTopCircuit(root, top);
  return Finish(root, top, b);
}

// Builds the top circuit while the text is parsed (a SectionSink): the document is never
// whole in memory. A netlist of 1e5 nodes held 100 MB as a document, and faulting that memory
// in was a fifth of its set-up. Only for the usual order, where what the components depend on
// comes first ("parameters", "fluids" and "subcircuits" before "components"), nothing is
// inherited ("extends") and no --set names a component (it would change one already built);
// the top connections stream when they follow the components, as AddTopCircuit adds them.
// Anything else, and any bad input while parsing, goes to LoadParsed, which names the first
// error in the document's order; once complete, the instances and connections are LoadParsed's.
class StreamingLoad final : public SectionSink {
 public:
  StreamingLoad(const std::string& source, const std::vector<Override>& overrides, const core::Registry& registry,
                const std::string& base_dir)
      : source_(source), overrides_(overrides), b_{registry, base_dir, {}, {}, {}, {}, {}, {}, {}} {}

  static bool Applies(const std::vector<Override>& overrides) {
    return std::none_of(overrides.begin(), overrides.end(),
                        [](const Override& o) { return o.name.find('.') != std::string::npos; });
  }

  bool Open(const std::string& key, bool array, const std::function<Json()>& before) override {
    if (key == "components" && !array && section_ == kNone) {
      Json head = before();
      if (head.contains("extends")) return false;
      Prepare(head, source_, overrides_, top_, b_);
      section_ = kComponents;
      return true;
    }
    if (key == "connections" && array && section_ == kComponents) {
      list_ = b_.AddList("connections");
      section_ = kConnections;
      return true;
    }
    return false;
  }

  void Take(const std::string& key, std::size_t index, Json&& value) override {
    if (section_ == kConnections) {
      b_.AddConnection(value, list_, index, "");
    } else {
      names_.push_back(std::hash<std::string>{}(key));
      b_.AddTopComponent(key, value, top_);
    }
  }

  /// Whether the document, parsed, is one this load takes: the order above, no component name
  /// twice (equal hashes: LoadParsed decides). Then its remaining keys are checked.
  bool Complete(const Json& root) {
    if (section_ == kNone) return false;
    bool after = false;
    for (const auto& [key, value] : root.items()) {
      if (key == "extends" || key == "disconnect" || key == "ports") return false;
      after |= key == "components";
      if (after && (key == "parameters" || key == "fluids" || key == "subcircuits")) return false;
    }
    std::sort(names_.begin(), names_.end());
    if (std::adjacent_find(names_.begin(), names_.end()) != names_.end()) return false;
    CheckKeys(root, "", KeyNames(NetlistKeys()));
    return true;
  }

  LoadedNetlist Build(Json& root) {
    if (const Json* conns = Find(root, "connections"); conns != nullptr && list_ < 0) {
      b_.AddConnections(*conns, "connections", "");
    }
    root.erase("components");
    root.erase("connections");
    return Finish(root, top_, b_);
  }

 private:
  enum Section { kNone, kComponents, kConnections };
  const std::string& source_;
  const std::vector<Override>& overrides_;
  Scope top_;
  Builder b_;
  Section section_ = kNone;
  int list_ = -1;              // the top connections' list, when they stream
  std::vector<size_t> names_;  // hashes of the components' names
};

LoadedNetlist LoadText(std::string text, const std::string& source, const std::vector<Override>& overrides,
                       const core::Registry& registry, const std::string& base_dir) {
  try {
    if (auto out = LoadNetlistStreamed(text, source, overrides, registry, base_dir)) return std::move(*out);
  } catch (const InputError&) {
    if (text.empty()) throw;  // released: the document was taken, and the error is the document's way's too
  }
  Json root = ParseJson(text, source);
  text = {};  // gone before the network is built
  return LoadParsed(std::move(root), source, overrides, registry, base_dir);
}

}  // namespace

LoadedNetlist LoadNetlistFile(const std::string& path, const std::vector<Override>& overrides,
                              const core::Registry& registry) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return LoadText(ReadFile(path, "netlist"), path, overrides, registry, dir.empty() ? "." : dir);
}

LoadedNetlist LoadNetlistText(const std::string& text, const std::string& source, const std::vector<Override>& overrides,
                              const core::Registry& registry, const std::string& base_dir) {
  return LoadText(text, source, overrides, registry, base_dir);
}

LoadedNetlist LoadNetlistDocument(const std::string& text, const std::string& source,
                                  const std::vector<Override>& overrides, const core::Registry& registry,
                                  const std::string& base_dir) {
  return LoadParsed(ParseJson(text, source), source, overrides, registry, base_dir);
}

std::optional<LoadedNetlist> LoadNetlistStreamed(std::string& text, const std::string& source,
                                                 const std::vector<Override>& overrides,
                                                 const core::Registry& registry, const std::string& base_dir) {
  if (!StreamingLoad::Applies(overrides)) return std::nullopt;
  StreamingLoad load(source, overrides, registry, base_dir);
  Json root = ParseJson(text, source, &load);
  if (!load.Complete(root)) return std::nullopt;
  text = {};  // gone before the network is built
  return load.Build(root);
}

}  // namespace hydromech::netlists
