#include "netlists/loader.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/expression.hpp"

namespace hydromech::netlists {

using Json = nlohmann::ordered_json;
using core::InputError;

namespace {

std::string Dump(const Json& j) {
  std::string s = j.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

void CheckKeys(const Json& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : obj.items()) {
    if (allowed.count(key)) continue;
    std::string names;
    for (const std::string& a : allowed) names += " " + a;
    throw InputError(path + (path.empty() ? "" : ".") + key + ": unknown key (expected one of:" + names + ")");
  }
}

const Json& Require(const Json& obj, const std::string& key, const std::string& path) {
  if (!obj.contains(key)) throw InputError(path + ": missing \"" + key + "\"");
  return obj.at(key);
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
  std::vector<std::string> Names() const {
    std::vector<std::string> n;
    for (const auto& [k, v] : values_) n.push_back(k);
    return n;
  }

 private:
  const Scope* parent_;
  std::map<std::string, core::Quantity> values_;
};

/// A number, a quantity string ("145 bar") or an expression over parameters ("PS*0.82").
core::Quantity EvaluateValue(const Json& v, const std::string& path, const Scope& scope) {
  if (v.is_number()) {
    core::Quantity q;
    q.si = v.get<double>();
    return q;
  }
  if (!v.is_string()) throw InputError(path + ": expected a number or quantity, got " + Dump(v));
  const std::string s = v.get<std::string>();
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
  if (!v.is_array()) throw InputError(path + ": expected an array of rows like [[0, 1], [2, 3]], got " + Dump(v));
  core::Table t;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string rp = path + "[" + std::to_string(i) + "]";
    if (!v[i].is_array()) throw InputError(rp + ": expected a row [t, y], got " + Dump(v[i]));
    std::vector<double> row;
    for (size_t k = 0; k < v[i].size(); ++k) {
      row.push_back(RealValue(v[i][k], rp + "[" + std::to_string(k) + "]", scope, ""));
    }
    t.push_back(std::move(row));
  }
  return t;
}

core::Fluid ParseFluid(const std::string& name, const Json& j, const std::string& path, const Scope& scope) {
  if (!j.is_object()) throw InputError(path + ": expected an object");
  CheckKeys(j, path, {"rho", "nu", "lambda", "T", "T0", "beta_l", "K0", "m", "R", "gamma", "P0", "liquid", "air", "doc"});
  core::Fluid f;
  f.name = name;
  const auto real = [&](const char* key, const char* unit, double& out) {
    if (j.contains(key)) out = RealValue(j.at(key), path + "." + key, scope, unit);
  };
  real("rho", "kg/m^3", f.rho);
  real("nu", "m^2/s", f.nu);
  real("lambda", "1/K", f.lambda);
  real("T", "K", f.T);
  real("T0", "K", f.T0);
  real("beta_l", "Pa", f.beta_l);
  f.K0 = f.beta_l;
  real("K0", "Pa", f.K0);
  real("m", "1", f.m);
  real("R", "1", f.R);
  real("gamma", "1", f.gamma);
  real("P0", "Pa", f.P0);
  if (j.contains("liquid")) {
    const std::string s = j.at("liquid").is_string() ? j.at("liquid").get<std::string>() : "";
    static const std::map<std::string, core::LiquidBulkModel> kModels{
        {"constant", core::LiquidBulkModel::kConstant},
        {"secant", core::LiquidBulkModel::kSecant},
        {"tangent", core::LiquidBulkModel::kTangent},
        {"tangent_true_strain", core::LiquidBulkModel::kTangentTrueStrain}};
    auto it = kModels.find(s);
    if (it == kModels.end()) {
      throw InputError(path + ".liquid: expected constant, secant, tangent or tangent_true_strain, got " +
                       Dump(j.at("liquid")));
    }
    f.liquid = it->second;
  }
  if (j.contains("air")) {
    const std::string s = j.at("air").is_string() ? j.at("air").get<std::string>() : "";
    static const std::map<std::string, core::AirModel> kModels{
        {"none", core::AirModel::kNone}, {"cho", core::AirModel::kCho}, {"cho_exp", core::AirModel::kChoExp}};
    auto it = kModels.find(s);
    if (it == kModels.end()) throw InputError(path + ".air: expected none, cho or cho_exp, got " + Dump(j.at("air")));
    f.air = it->second;
  }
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
  return f;
}

struct Builder {
  const core::Registry& registry;
  std::string base_dir;
  std::map<std::string, core::Fluid> fluids;
  std::map<std::string, Json> subcircuits;  // name -> definition
  std::vector<core::InstanceSpec> instances;
  std::map<std::string, int> instance_index;         // flattened name -> index
  std::map<std::string, std::string> exposed;        // "cal.p" -> "cal.piston.a"
  std::vector<std::pair<std::vector<std::string>, std::string>> connections;  // flattened port names, path

  const core::Fluid& FluidFor(const Json& comp, const std::string& path, const std::string& inherited) {
    std::string name = inherited;
    if (comp.contains("fluid")) {
      if (!comp.at("fluid").is_string()) throw InputError(path + ".fluid: expected the name of a fluid");
      name = comp.at("fluid").get<std::string>();
    }
    if (name.empty()) {
      static const core::Fluid kDefault;
      if (fluids.size() == 1) return fluids.begin()->second;
      if (fluids.empty()) return kDefault;
      throw InputError(path + ": several fluids are defined; say which with \"fluid\"");
    }
    auto it = fluids.find(name);
    if (it == fluids.end()) throw InputError(path + ".fluid: no fluid named '" + name + "' in \"fluids\"");
    return it->second;
  }

  void AddCircuit(const Json& circuit, const std::string& path, const std::string& prefix, const Scope& scope,
                  double count, const std::string& fluid) {
    const Json& comps = Require(circuit, "components", path);
    if (!comps.is_object()) throw InputError(path + ".components: expected an object {name: {type, params}}");
    for (const auto& [name, comp] : comps.items()) {
      const std::string cpath = path + (path.empty() ? "" : ".") + "components." + name;
      if (name.empty() || name.find('.') != std::string::npos) {
        throw InputError(cpath + ": instance names must be non-empty and contain no '.'");
      }
      if (!comp.is_object()) throw InputError(cpath + ": expected an object with \"type\"");
      CheckKeys(comp, cpath, {"type", "params", "count", "fluid", "doc"});
      const Json& type_json = Require(comp, "type", cpath);
      if (!type_json.is_string()) throw InputError(cpath + ".type: expected a string");
      const std::string type = type_json.get<std::string>();
      double n = count;
      if (comp.contains("count")) {
        const double c = RealValue(comp.at("count"), cpath + ".count", scope, "1");
        if (!(c >= 1.0) || c != std::floor(c)) throw InputError(cpath + ".count: expected a whole number >= 1");
        n *= c;
      }
      const Json params = comp.contains("params") ? comp.at("params") : Json::object();
      if (!params.is_object()) throw InputError(cpath + ".params: expected an object");
      const std::string full = prefix + name;
      const std::string fluid_name = comp.contains("fluid") ? comp.at("fluid").get<std::string>() : fluid;
      if (auto sub = subcircuits.find(type); sub != subcircuits.end()) {
        AddSubcircuit(sub->second, type, params, cpath, full, scope, n, fluid_name);
        continue;
      }
      const core::Registry::Entry* entry = registry.Find(type);
      if (entry == nullptr) {
        throw InputError(cpath + ".type: unknown component type \"" + type +
                         "\" (hydromech components lists the types)");
      }
      core::GivenValues given;
      for (const auto& [pname, pval] : params.items()) {
        const std::string ppath = cpath + ".params." + pname;
        const core::ParamDecl* decl = nullptr;
        for (const core::ParamDecl& d : entry->declaration->params) {
          if (d.name == pname) decl = &d;
        }
        if (decl == nullptr) {
          given.reals[pname] = 0.0;  // BuildParameters names the unknown parameter
          continue;
        }
        switch (decl->kind) {
          case core::ParamKind::kReal: given.reals[pname] = RealValue(pval, ppath, scope, decl->unit); break;
          case core::ParamKind::kText:
            if (!pval.is_string()) throw InputError(ppath + ": expected a string, got " + Dump(pval));
            given.texts[pname] = pval.get<std::string>();
            break;
          case core::ParamKind::kTable: given.tables[pname] = TableValue(pval, ppath, scope); break;
        }
      }
      const core::Fluid& f = entry->declaration->uses_fluid ? FluidFor(comp, cpath, fluid) : core::Fluid{};
      core::Parameters p = core::BuildParameters(*entry->declaration, full, cpath, given, f);
      instance_index[full] = static_cast<int>(instances.size());
      instances.push_back(core::InstanceSpec{entry->create(p), n, cpath});
    }
    if (circuit.contains("connections")) {
      const Json& conns = circuit.at("connections");
      const std::string cp = path + (path.empty() ? "" : ".") + "connections";
      if (!conns.is_array()) throw InputError(cp + ": expected an array of lists of \"instance.port\"");
      for (size_t i = 0; i < conns.size(); ++i) {
        const std::string ip = cp + "[" + std::to_string(i) + "]";
        if (!conns[i].is_array() || conns[i].empty()) {
          throw InputError(ip + ": expected a list of \"instance.port\" strings, got " + Dump(conns[i]));
        }
        std::vector<std::string> ports;
        for (size_t k = 0; k < conns[i].size(); ++k) {
          if (!conns[i][k].is_string()) throw InputError(ip + "[" + std::to_string(k) + "]: expected \"instance.port\"");
          ports.push_back(prefix + conns[i][k].get<std::string>());
        }
        connections.emplace_back(std::move(ports), ip);
      }
    }
  }

  void AddSubcircuit(const Json& def, const std::string& type, const Json& params, const std::string& cpath,
                     const std::string& full, const Scope& parent_scope, double count, const std::string& fluid) {
    // Parameters: the definition's defaults (in its own scope), overridden by the instance's values
    // (evaluated in the parent scope).
    Scope scope(nullptr);
    const Json defaults = def.contains("parameters") ? def.at("parameters") : Json::object();
    for (const auto& [pname, pval] : params.items()) {
      if (!defaults.contains(pname)) {
        std::string names;
        for (const auto& [k, v] : defaults.items()) names += " " + k;
        throw InputError(cpath + ".params." + pname + ": subcircuit " + type + " has no parameter '" + pname +
                         "' (it has:" + names + ")");
      }
      scope.Set(pname, EvaluateValue(pval, cpath + ".params." + pname, parent_scope));
    }
    for (const auto& [pname, pval] : defaults.items()) {
      if (params.contains(pname)) continue;
      scope.Set(pname, EvaluateValue(pval, "subcircuits." + type + ".parameters." + pname, scope));
    }
    AddCircuit(def, "subcircuits." + type + "(" + full + ")", full + ".", scope, count, fluid);
    if (def.contains("ports")) {
      for (const auto& [pname, inner] : def.at("ports").items()) {
        exposed[full + "." + pname] = full + "." + inner.get<std::string>();
      }
    }
  }

  std::string ResolveExposed(std::string port) const {
    for (int guard = 0; guard < 64; ++guard) {
      auto it = exposed.find(port);
      if (it == exposed.end()) return port;
      port = it->second;
    }
    return port;
  }

  core::PortRef Resolve(const std::string& full_in, const std::string& path) const {
    const std::string full = ResolveExposed(full_in);
    const size_t dot = full.rfind('.');
    if (dot == std::string::npos) throw InputError(path + ": expected \"instance.port\", got \"" + full_in + "\"");
    const std::string inst = full.substr(0, dot), port = full.substr(dot + 1);
    auto it = instance_index.find(inst);
    if (it == instance_index.end()) {
      std::string names;
      for (const auto& [k, v] : instance_index) names += (names.empty() ? "" : ", ") + k;
      throw InputError(path + ": no component named '" + inst + "' (components: " + names + ")");
    }
    const core::ComponentBase& c = *instances[it->second].component;
    for (int p = 0; p < c.num_ports(); ++p) {
      if (c.declaration().ports[p].name == port) return core::PortRef{it->second, p};
    }
    std::string names;
    for (const core::PortDecl& pd : c.declaration().ports) names += " " + pd.name;
    throw InputError(path + ": " + c.declaration().type + " '" + inst + "' has no port '" + port + "' (ports:" + names +
                     ")");
  }
};

Json ParseJson(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const Json::parse_error& e) {
    size_t line = 1, col = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    if (const size_t p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": malformed JSON: " + what);
  }
}

std::string ReadFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void ApplyOverrides(Json& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    Json value;
    try {
      value = Json::parse(o.value);
    } catch (const Json::parse_error&) {
      value = o.value;  // a quantity string such as 150bar
    }
    const std::string where = "--set " + o.name;
    const size_t dot = o.name.find('.');
    if (dot == std::string::npos) {
      if (!root.contains("parameters") || !root["parameters"].contains(o.name)) {
        std::string names;
        if (root.contains("parameters")) {
          for (const auto& [k, v] : root["parameters"].items()) names += " " + k;
        }
        throw InputError(where + ": the netlist has no parameter '" + o.name + "' (parameters:" + names +
                         "; a component parameter is instance.name)");
      }
      root["parameters"][o.name] = value;
      continue;
    }
    const std::string inst = o.name.substr(0, dot), param = o.name.substr(dot + 1);
    if (!root.contains("components") || !root["components"].contains(inst)) {
      throw InputError(where + ": no component named '" + inst + "'");
    }
    Json& comp = root["components"][inst];
    if (param == "count") {
      comp["count"] = value;
    } else {
      comp["params"][param] = value;
    }
  }
}


/// "extends": a netlist that starts from another and changes parts of it.
/// Parameters, fluids, subcircuits and simulation keys override; a component
/// entry replaces the base's (or, without a new "type", merges its params);
/// null deletes a component and its ports from the connections; a connection
/// that names a port already connected in the base joins that node; outputs
/// replace the base's.
Json ResolveExtends(Json root, const std::string& base_dir, int depth) {
  if (!root.contains("extends")) return root;
  if (depth > 8) throw InputError("extends: nested too deeply (a cycle?)");
  if (!root["extends"].is_string()) throw InputError("extends: expected the path of a netlist");
  const std::filesystem::path path = std::filesystem::path(base_dir) / root["extends"].get<std::string>();
  const std::string dir = path.parent_path().string();
  Json base = ParseJson(ReadFile(path.string(), "extends"), path.string());
  if (!base.is_object()) throw InputError(path.string() + ": the netlist must be a JSON object");
  base = ResolveExtends(std::move(base), dir.empty() ? "." : dir, depth + 1);
  if (base.contains("subcircuits")) {
    for (auto& [name, def] : base["subcircuits"].items()) {
      if (def.is_string()) {
        def = std::filesystem::absolute(std::filesystem::path(dir) / def.get<std::string>()).lexically_normal().string();
      }
    }
  }
  Json merged = base;
  merged.erase("extends");
  merged.erase("disconnect");
  for (const char* key : {"name", "description", "notes", "outputs"}) {
    if (root.contains(key)) merged[key] = root[key];
  }
  for (const char* key : {"parameters", "fluids", "subcircuits", "simulation"}) {
    if (!root.contains(key)) continue;
    if (!root[key].is_object()) throw InputError(std::string(key) + ": expected an object");
    for (const auto& [k, v] : root[key].items()) merged[key][k] = v;
  }
  Json& conns = merged["connections"];
  if (!conns.is_array()) conns = Json::array();
  // "disconnect": ports taken out of the base's nodes, so that an element can be
  // inserted between them (a pipe between the valve block and the stand).
  if (root.contains("disconnect")) {
    if (!root["disconnect"].is_array()) throw InputError("disconnect: expected a list of \"instance.port\"");
    for (const Json& port : root["disconnect"]) {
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
      if (!found) throw InputError("disconnect: " + Dump(port) + " is not connected in the base netlist");
      conns = kept;
    }
  }
  if (root.contains("components")) {
    if (!root["components"].is_object()) throw InputError("components: expected an object");
    for (const auto& [name, comp] : root["components"].items()) {
      Json& comps = merged["components"];
      if (comp.is_null()) {
        if (!comps.contains(name)) throw InputError("components." + name + ": null deletes a component of the base, but it has none named '" + name + "'");
        comps.erase(name);
        Json kept = Json::array();
        for (const Json& c : conns) {
          Json node = Json::array();
          for (const Json& port : c) {
            const std::string s = port.is_string() ? port.get<std::string>() : "";
            if (s.rfind(name + ".", 0) != 0) node.push_back(port);
          }
          if (node.size() > 1) kept.push_back(node);
        }
        conns = kept;
      } else if (comps.contains(name) && comp.is_object() &&
                 (!comp.contains("type") || comp["type"] == comps[name]["type"])) {
        for (const auto& [k, v] : comp.items()) {
          if (k == "params" && v.is_object()) {
            for (const auto& [pk, pv] : v.items()) comps[name]["params"][pk] = pv;
          } else {
            comps[name][k] = v;
          }
        }
      } else {
        comps[name] = comp;
      }
    }
  }
  if (root.contains("connections")) {
    if (!root["connections"].is_array()) throw InputError("connections: expected an array");
    for (const Json& c : root["connections"]) {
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
  return merged;
}

}  // namespace

Override ParseOverride(const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + arg + ": expected NAME=VALUE");
  return Override{arg.substr(0, eq), arg.substr(eq + 1)};
}

LoadedNetlist LoadNetlistFile(const std::string& path, const std::vector<Override>& overrides,
                              const core::Registry& registry) {
  const std::string text = ReadFile(path, "netlist");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return LoadNetlistText(text, path, overrides, registry, dir.empty() ? "." : dir);
}

LoadedNetlist LoadNetlistText(const std::string& text, const std::string& source, const std::vector<Override>& overrides,
                              const core::Registry& registry, const std::string& base_dir) {
  Json root = ParseJson(text, source);
  if (!root.is_object()) throw InputError(source + ": the netlist must be a JSON object");
  CheckKeys(root, "", {"name", "description", "version", "extends", "disconnect", "parameters", "fluids",
                       "subcircuits", "components", "connections", "simulation", "outputs", "notes"});
  root = ResolveExtends(std::move(root), base_dir, 0);
  ApplyOverrides(root, overrides);

  LoadedNetlist out;
  if (root.contains("name")) out.name = root["name"].is_string() ? root["name"].get<std::string>() : "";
  if (root.contains("description") && root["description"].is_string()) out.description = root["description"];

  Scope top;
  if (root.contains("parameters")) {
    if (!root["parameters"].is_object()) throw InputError("parameters: expected an object {name: value}");
    for (const auto& [name, value] : root["parameters"].items()) {
      top.Set(name, EvaluateValue(value, "parameters." + name, top));
    }
  }

  Builder b{registry, base_dir, {}, {}, {}, {}, {}, {}};
  if (root.contains("fluids")) {
    if (!root["fluids"].is_object()) throw InputError("fluids: expected an object {name: {rho, nu, ...}}");
    for (const auto& [name, f] : root["fluids"].items()) b.fluids[name] = ParseFluid(name, f, "fluids." + name, top);
  }
  if (root.contains("subcircuits")) {
    for (const auto& [name, def] : root["subcircuits"].items()) {
      const std::string sp = "subcircuits." + name;
      if (def.is_string()) {
        // A library file, relative to this netlist.
        const std::string file = (std::filesystem::path(base_dir) / def.get<std::string>()).string();
        Json sub = ParseJson(ReadFile(file, sp), file);
        if (!sub.is_object()) throw InputError(file + ": a subcircuit must be a JSON object");
        b.subcircuits[name] = std::move(sub);
      } else if (def.is_object()) {
        b.subcircuits[name] = def;
      } else {
        throw InputError(sp + ": expected an object or the path of a subcircuit file");
      }
      CheckKeys(b.subcircuits[name], sp, {"description", "doc", "ports", "parameters", "components", "connections", "name"});
    }
  }
  b.AddCircuit(root, "", "", top, 1.0, "");

  // Nodes: union of the connections, with the exposed ports of subcircuits merged into their inner port.
  std::vector<core::ConnectionSpec> conns;
  for (const auto& [ports, path] : b.connections) {
    core::ConnectionSpec spec;
    spec.path = path;
    for (size_t k = 0; k < ports.size(); ++k) {
      const std::string where = path + "[" + std::to_string(k) + "]";
      const core::PortRef ref = b.Resolve(ports[k], where);
      spec.ports.push_back(ref);
    }
    conns.push_back(std::move(spec));
  }
  // A port in two connections of a subcircuit boundary merges them; at one level it is an error
  // (the network reports it). Merge connections that share a port reached through an exposed port.
  std::vector<core::ConnectionSpec> merged;
  std::map<std::pair<int, int>, size_t> owner;
  for (core::ConnectionSpec& spec : conns) {
    std::optional<size_t> target;
    for (const core::PortRef& r : spec.ports) {
      auto it = owner.find({r.instance, r.port});
      if (it != owner.end()) target = it->second;
    }
    bool through_exposed = false;
    if (target) {
      for (size_t k = 0; k < spec.ports.size(); ++k) {
        const auto& raw = b.connections[&spec - conns.data()].first[k];
        if (b.ResolveExposed(raw) != raw) through_exposed = true;
      }
    }
    if (target && through_exposed) {
      for (const core::PortRef& r : spec.ports) {
        bool dup = false;
        for (const core::PortRef& q : merged[*target].ports) dup |= q.instance == r.instance && q.port == r.port;
        if (!dup) {
          merged[*target].ports.push_back(r);
          owner[{r.instance, r.port}] = *target;
        }
      }
      continue;
    }
    for (const core::PortRef& r : spec.ports) owner[{r.instance, r.port}] = merged.size();
    merged.push_back(std::move(spec));
  }

  out.network = std::make_unique<core::Network>(std::move(b.instances), merged);

  if (root.contains("simulation")) {
    const Json& s = root["simulation"];
    if (!s.is_object()) throw InputError("simulation: expected an object");
    CheckKeys(s, "simulation", {"t0", "t_end", "rtol", "atol", "output_interval", "init", "max_step", "reduce"});
    const auto real = [&](const char* key, const char* unit, double& v) {
      if (s.contains(key)) v = RealValue(s.at(key), std::string("simulation.") + key, top, unit);
    };
    real("t0", "s", out.simulation.t0);
    real("t_end", "s", out.simulation.t_end);
    real("rtol", "1", out.simulation.rtol);
    real("atol", "1", out.simulation.atol);
    real("output_interval", "s", out.simulation.output_interval);
    real("max_step", "s", out.simulation.max_step);
    if (s.contains("reduce")) {
      if (!s["reduce"].is_boolean()) throw InputError("simulation.reduce: expected true or false, got " + Dump(s["reduce"]));
      out.simulation.reduce = s["reduce"].get<bool>();
    }
    if (s.contains("init")) {
      if (!s["init"].is_string() || (s["init"] != "steady" && s["init"] != "given")) {
        throw InputError("simulation.init: expected \"steady\" or \"given\", got " + Dump(s["init"]));
      }
      out.simulation.init = s["init"].get<std::string>();
    }
    if (!(out.simulation.rtol > 0.0)) throw InputError("simulation.rtol: must be positive");
    if (!(out.simulation.atol > 0.0)) throw InputError("simulation.atol: must be positive");
    if (!(out.simulation.output_interval > 0.0)) throw InputError("simulation.output_interval: must be positive");
    if (!(out.simulation.t_end > out.simulation.t0)) throw InputError("simulation.t_end: must be after t0");
  }

  if (root.contains("outputs")) {
    const Json& o = root["outputs"];
    if (!o.is_array()) throw InputError("outputs: expected an array");
    for (size_t i = 0; i < o.size(); ++i) {
      const std::string op = "outputs[" + std::to_string(i) + "]";
      OutputSpec spec;
      if (o[i].is_string()) {
        spec.name = spec.variable = o[i].get<std::string>();
      } else if (o[i].is_object() && o[i].contains("var") && o[i]["var"].is_string()) {
        CheckKeys(o[i], op, {"name", "var", "scale", "doc"});
        spec.variable = o[i]["var"].get<std::string>();
        if (o[i].contains("scale")) spec.scale = RealValue(o[i]["scale"], op + ".scale", top, "");
        spec.name = o[i].contains("name") ? o[i]["name"].get<std::string>() : spec.variable;
      } else {
        throw InputError(op + ": expected \"instance.variable\" or {\"name\": alias, \"var\": \"instance.variable\", \"scale\": factor}");
      }
      out.outputs.push_back(spec);
    }
  } else {
    for (const std::string& v : out.network->variable_names()) out.outputs.push_back({v, v});
  }
  // Probes resolve against the flattened names; an exposed subcircuit port
  // ("stand.p") is translated to its inner port when the name does not resolve as is.
  for (size_t i = 0; i < out.outputs.size(); ++i) {
    const std::string& var = out.outputs[i].variable;
    try {
      out.probes.push_back(out.network->FindProbe(var));
      continue;
    } catch (const InputError& direct) {
      const bool der = var.rfind("der(", 0) == 0;
      const std::string body = der ? var.substr(4) : var;
      for (const auto& [outer, inner] : b.exposed) {
        if (body.rfind(outer, 0) != 0 || !(body.size() == outer.size() || body[outer.size()] == '.' ||
                                           body[outer.size()] == ')')) {
          continue;
        }
        try {
          out.probes.push_back(
              out.network->FindProbe((der ? "der(" : "") + b.ResolveExposed(outer) + body.substr(outer.size())));
          break;
        } catch (const InputError&) {
        }
      }
      if (out.probes.size() != i + 1) throw InputError("outputs[" + std::to_string(i) + "]: " + direct.what());
    }
  }
  return out;
}

}  // namespace hydromech::netlists
