#include "netlists/schema.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/catalog.hpp"
#include "netlists/json_access.hpp"
#include "netlists/metric_specs.hpp"
#include "netlists/netlist_keys.hpp"
#include "solvers/simulation_options.hpp"

namespace hydromech::netlists {

namespace {

Json Ref(const std::string& def) { return Json{{"$ref", "#/$defs/" + def}}; }

Json Described(Json schema, const std::string& doc) {
  schema["description"] = doc;
  return schema;
}

Json Strings() { return Json{{"type", "string"}}; }

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const char* DocOf(const std::vector<KeyDoc>& keys, const std::string& key) {
  for (const KeyDoc& k : keys) {
    if (key == k.key) return k.doc;
  }
  throw core::InternalError("netlist_keys.hpp: no key " + key);
}

/// "instance.port": at least two names joined by '.', none empty (a port inside a subcircuit
/// instance is "stand.chamber.a"); last: the names the final part may take ("" any).
std::string PortPattern(const std::string& last = "") {
  return "^[^.]+(\\.[^.]+)*\\.(" + (last.empty() ? std::string("[^.]+") : last) + ")$";
}

/// A regular expression matching exactly one of the names (letters, digits, '_' and '-' stay as they are).
std::string Alternation(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    out += out.empty() ? "" : "|";
    for (char c : n) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') out.push_back('\\');
      out.push_back(c);
    }
  }
  return out;
}

/// A number in SI, bounded like the declaration; or a quantity or expression string.
Json RealSchema(const core::ParamDecl& p) {
  Json number{{"type", p.kind == core::ParamKind::kInteger ? "integer" : "number"}};
  if (std::isfinite(p.lo)) number[p.lo_open ? "exclusiveMinimum" : "minimum"] = p.lo;
  if (std::isfinite(p.hi)) number[p.hi_open ? "exclusiveMaximum" : "maximum"] = p.hi;
  Json s{{"anyOf", Json::array({number, Ref("valueText")})}};
  if (!std::isnan(p.default_value)) s["default"] = p.default_value;
  return s;
}

Json TableSchema(const core::ParamDecl& p) {
  Json s{{"type", "array"}, {"items", {{"type", "array"}, {"items", Ref("value")}}}};
  try {
    if (!p.default_text.empty()) s["default"] = ParseJson(p.default_text, p.name);
  } catch (const core::InputError&) {
    // A default that is not JSON stays in the description only.
  }
  return s;
}

/// A text parameter: one of its allowed values, or the name of a text parameter of the
/// netlist or the enclosing subcircuit that holds one (the root narrows that where it can).
Json TextSchema(const core::ParamDecl& p) {
  Json s = Strings();
  if (!p.allowed.empty()) s = Json{{"anyOf", Json::array({Json{{"enum", p.allowed}}, Ref("parameterName")})}};
  if (!p.default_text.empty()) s["default"] = p.default_text;
  return s;
}

/// "volume [m^3]; required; admissible (0, inf)".
std::string ParamDoc(const core::ParamDecl& p) {
  std::string doc = p.doc;
  if (p.kind == core::ParamKind::kReal || p.kind == core::ParamKind::kInteger) {
    doc += " [" + (p.unit.empty() ? std::string("signal: SI of what it carries") : p.unit) + "]";
  }
  doc += "; " + std::string(p.kind == core::ParamKind::kTable ? "table [[t, y], ...]; " : "") +
         "default: " + ParamDefaultText(p);
  const std::string a = ParamAdmissibleText(p);
  return a.empty() ? doc : doc + "; admissible: " + a;
}

Json ParamSchema(const core::ParamDecl& p) {
  switch (p.kind) {
    case core::ParamKind::kReal:
    case core::ParamKind::kInteger: return Described(RealSchema(p), ParamDoc(p));
    case core::ParamKind::kText: return Described(TextSchema(p), ParamDoc(p));
    case core::ParamKind::kTable: return Described(TableSchema(p), ParamDoc(p));
  }
  return Json::object();
}

/// A type's doc, its ports and its alternatives: what the editor shows for "type".
std::string TypeDoc(const core::Declaration& d) {
  std::string s = d.doc + "\nports:";
  for (const core::PortDecl& p : d.ports) s += "\n  " + p.name + ": " + PortKindText(p) + (p.doc.empty() ? "" : "; " + p.doc);
  if (d.ports.empty()) s += " none";
  for (const core::Alternatives& g : d.alternatives) s += "\nparameters: " + AlternativesText(g);
  if (d.uses_fluid) s += "\nuses the netlist's fluid (\"fluid\": name)";
  return s;
}

Json ParamsOf(const core::Declaration& d) {
  Json props = Json::object();
  for (const core::ParamDecl& p : d.params) props[p.name] = ParamSchema(p);
  return Json{{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
}

/// if "type" is `type` then `then`.
Json IfType(const std::string& type, Json then) {
  return Json{{"if", {{"properties", {{"type", {{"const", type}}}}}, {"required", {"type"}}}}, {"then", std::move(then)}};
}

Json ParamsThen(Json params) { return Json{{"properties", {{"params", std::move(params)}}}}; }

Json TypeCompletion(const core::Registry& registry, const std::vector<Subcircuit>& library) {
  Json any = Json::array();
  for (const auto& [type, entry] : registry.entries()) any.push_back(Described(Json{{"const", type}}, TypeDoc(*entry.declaration)));
  for (const Subcircuit& sc : library) {
    std::string doc = sc.description + "\nsubcircuit file netlists/library/" + sc.file + " (\"subcircuits\": {\"" + sc.name +
                      "\": \"library/" + sc.file + "\"})\nports:";
    for (const auto& [port, inner] : sc.ports) doc += "\n  " + port + " -> " + inner;
    any.push_back(Described(Json{{"const", sc.name}}, doc));
  }
  any.push_back(Described(Strings(), "a subcircuit type defined in \"subcircuits\" (of this netlist or of its base)"));
  return Json{{"anyOf", any}};
}

/// One entry of "components": null (with extends: deletes the base's), or an instance whose
/// "params" follow its type's declaration; a subcircuit type's take values of its parameters.
Json ComponentSchema(const core::Registry& registry, const std::vector<Subcircuit>& library) {
  Json props = Json::object();
  for (const KeyDoc& k : ComponentKeys()) props[k.key] = Described(Json::object(), k.doc);
  props["type"] = Described(TypeCompletion(registry, library), DocOf(ComponentKeys(), "type"));
  props["params"]["type"] = "object";
  props["count"]["anyOf"] = Json::array({Json{{"type", "integer"}, {"minimum", 1}, {"maximum", kMaxCount}}, Ref("value")});
  props["fluid"]["type"] = "string";
  Json all = Json::array();
  for (const auto& [type, entry] : registry.entries()) all.push_back(IfType(type, ParamsThen(ParamsOf(*entry.declaration))));
  for (const Subcircuit& sc : library) {  // completion only: a netlist may give the name another definition
    Json params = Json::object();
    for (const auto& [name, def] : sc.parameters) params[name] = Described(Ref("value"), "default: " + def);
    all.push_back(IfType(sc.name, ParamsThen(Json{{"properties", params}})));
  }
  all.push_back(Json{{"if", {{"required", {"type"}}, {"properties", {{"type", {{"not", Ref("registeredType")}}}}}}},
                     {"then", ParamsThen(Json{{"additionalProperties", Ref("value")}})}});
  return Json{{"type", Json::array({"object", "null"})},
              {"properties", props},
              {"additionalProperties", false},
              {"allOf", all}};
}

/// Where a netlist cannot name a text parameter in place of a value: the allowed texts only.
Json StrictTextsSchema(const core::Registry& registry) {
  Json all = Json::array();
  for (const auto& [type, entry] : registry.entries()) {
    Json props = Json::object();
    for (const core::ParamDecl& p : entry.declaration->params) {
      if (p.kind == core::ParamKind::kText && !p.allowed.empty()) props[p.name] = Json{{"enum", p.allowed}};
    }
    if (!props.empty()) all.push_back(IfType(type, ParamsThen(Json{{"properties", props}})));
  }
  return Json{{"allOf", all}};
}

Json ObjectOf(const std::vector<KeyDoc>& keys) {
  Json props = Json::object();
  for (const KeyDoc& k : keys) props[k.key] = Described(Json::object(), k.doc);
  return Json{{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
}

Json FluidSchema() {
  const core::Fluid defaults;
  Json props = Json::object();
  for (const FluidKey& k : FluidRealKeys()) {
    props[k.key] = Described(Ref("value"), std::string(k.doc) + " [" + k.unit + "]; default " + Number(defaults.*k.member));
    props[k.key]["default"] = defaults.*k.member;
  }
  Json s = ObjectOf(FluidTextKeys());
  for (auto& [key, value] : props.items()) s["properties"][key] = value;
  Json liquid = Json::array(), air = Json::array();
  for (const auto& [name, model] : LiquidModels()) liquid.push_back(name);
  for (const auto& [name, model] : AirModels()) air.push_back(name);
  s["properties"]["liquid"]["enum"] = liquid;
  s["properties"]["air"]["enum"] = air;
  s["properties"]["doc"]["type"] = "string";
  return s;
}

Json SimulationSchema() {
  using Kind = solvers::SimulationOption::Kind;
  using Bound = solvers::SimulationOption::Bound;
  const solvers::SimulationOptions defaults;
  Json props = Json::object();
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) {
    Json s;
    std::string doc = o.help;
    if (o.kind == Kind::kReal) {
      Json number{{"type", "number"}};
      if (o.bound == Bound::kPositive) number["exclusiveMinimum"] = 0;
      if (o.bound == Bound::kNonNegative) number["minimum"] = 0;
      if (o.bound == Bound::kBdfOrder) number.update(Json{{"type", "integer"}, {"minimum", 1}, {"maximum", 5}});
      s = Json{{"anyOf", Json::array({number, Ref("valueText")})},
               {"default", defaults.*o.real}};
      doc += " [" + std::string(o.unit) + "]";
    } else if (o.kind == Kind::kSwitch) {
      s = Json{{"type", "boolean"}, {"default", defaults.*o.on}};
    } else {
      s = Json{{"enum", {"steady", "given"}}, {"default", defaults.init == solvers::InitMode::kSteady ? "steady" : "given"}};
    }
    doc += std::string("; flag ") + o.flag;
    props[o.key] = Described(s, doc);
  }
  return Json{{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
}

Json OutputsSchema() {
  Json entry = ObjectOf(OutputKeys());
  entry["required"] = {"var"};
  for (const char* key : {"var", "name", "unit", "doc"}) entry["properties"][key]["type"] = "string";
  entry["properties"]["scale"].update(Ref("value"));
  const Json probe = Described(Json{{"type", "string"}, {"minLength", 1}}, DocOf(OutputKeys(), "var"));
  return Json{{"anyOf", Json::array({Json{{"const", "all"}},
                                     Json{{"type", "array"}, {"minItems", 1}, {"items", {{"anyOf", {probe, entry}}}}}})}};
}

Json MetricSchema() {
  Json m = ObjectOf(MetricKeys());
  m["required"] = {"kind"};
  m["properties"]["kind"]["enum"] = MetricKindNames();
  m["properties"]["direction"]["enum"] = MetricDirectionNames();
  m["properties"]["derivative"].update(Json{{"type", "integer"}, {"minimum", 0}, {"maximum", 2}});
  m["properties"]["scale"]["type"] = "number";
  for (const char* key : {"of", "unit", "doc"}) m["properties"][key]["type"] = "string";
  for (const char* key : {"at", "from", "to", "level", "since", "value", "max_zeta", "f_min", "min", "max"}) {
    m["properties"][key].update(Ref("value"));
  }
  m["if"] = {{"properties", {{"kind", {{"enum", Json::array({"expr", "resonance"})}}}}}};
  m["else"] = {{"required", {"of"}}};
  return m;
}

Json ReportSchema() {
  Json plot = ObjectOf(PlotKeys());
  plot["required"] = {"y"};
  plot["properties"]["title"]["type"] = "string";
  plot["properties"]["y"].update(Json{{"type", "array"}, {"items", Strings()}});
  for (const char* key : {"from", "to"}) plot["properties"][key].update(Ref("value"));
  Json r = ObjectOf(ReportKeys());
  r["properties"]["title"]["type"] = "string";
  r["properties"]["plots"].update(Json{{"type", "array"}, {"items", plot}});
  return r;
}

Json ConnectionsSchema() {
  return Json{{"type", "array"},
              {"items", {{"type", "array"}, {"minItems", 1}, {"items", {{"type", "string"}, {"pattern", PortPattern()}}}}}};
}

Json ComponentsSchema() {
  return Json{{"type", "object"}, {"propertyNames", {{"pattern", "^[^.]+$"}}}, {"additionalProperties", Ref("component")}};
}

Json SubcircuitSchema() {
  Json s = ObjectOf(SubcircuitKeys());
  s["required"] = {"components"};
  for (const char* key : {"$schema", "name", "description", "doc"}) s["properties"][key]["type"] = "string";
  s["properties"]["ports"].update(
      Json{{"type", "object"}, {"additionalProperties", {{"type", "string"}, {"pattern", PortPattern()}}}});
  s["properties"]["parameters"].update(Json{{"type", "object"}, {"additionalProperties", Ref("value")}});
  s["properties"]["components"].update(ComponentsSchema());
  s["properties"]["connections"].update(ConnectionsSchema());
  return s;
}

Json NetlistProperties() {
  Json s = ObjectOf(NetlistKeys());
  Json& p = s["properties"];
  for (const char* key : {"$schema", "name", "description", "extends"}) p[key]["type"] = "string";
  p["disconnect"].update(Json{{"type", "array"}, {"items", {{"type", "string"}, {"pattern", PortPattern()}}}});
  p["parameters"].update(Json{{"type", "object"}, {"additionalProperties", Ref("value")}});
  p["fluids"].update(Json{{"type", "object"}, {"additionalProperties", Ref("fluid")}});
  p["subcircuits"].update(Json{{"type", "object"},
                               {"additionalProperties", {{"anyOf", {Described(Strings(), "the path of a subcircuit file"),
                                                                     Ref("subcircuit")}}}}});
  p["components"].update(ComponentsSchema());
  p["connections"].update(ConnectionsSchema());
  p["simulation"].update(Ref("simulation"));
  p["outputs"].update(OutputsSchema());
  p["metrics"].update(Json{{"type", "object"}, {"additionalProperties", {{"anyOf", {Json{{"type", "null"}}, Ref("metric")}}}}});
  p["report"].update(Ref("report"));
  return s;
}

/// What holds only where the netlist stands alone: without "extends" every component has a
/// type; without "extends" and "subcircuits" the types are registered ones and every port
/// one a type declares; without "extends" and a word among the parameters (a text parameter
/// a component could name) text parameters take their allowed values only.
Json RootConditions(const core::Registry& registry) {
  std::set<std::string> ports;
  for (const auto& [type, entry] : registry.entries()) {
    for (const core::PortDecl& p : entry.declaration->ports) ports.insert(p.name);
  }
  const Json extends{{"required", {"extends"}}};
  const Json each_component = Json{{"type", "object"}, {"required", {"type"}}};
  const Json word{{"type", "string"}, {"pattern", "^[A-Za-z][A-Za-z0-9_-]*$"}};
  const Json word_parameter{{"required", {"parameters"}},
                            {"properties", {{"parameters", {{"not", {{"additionalProperties", {{"not", word}}}}}}}}}};
  Json standalone{{"properties",
                   {{"components", {{"additionalProperties", {{"properties", {{"type", Ref("registeredType")}}}}}}},
                    {"connections", {{"items", {{"items", {{"pattern", PortPattern(Alternation(ports))}}}}}}}}}};
  return Json::array(
      {Json{{"if", extends},
            {"else", {{"required", {"components"}}, {"properties", {{"components", {{"additionalProperties", each_component}}}}}}}},
       Json{{"if", {{"anyOf", {extends, Json{{"required", {"subcircuits"}}}}}}}, {"else", standalone}},
       Json{{"if", {{"anyOf", {extends, word_parameter}}}},
            {"else", {{"properties", {{"components", {{"additionalProperties", Ref("strictTexts")}}}}}}}}});
}

Json Defs(const core::Registry& registry, const std::vector<Subcircuit>& library) {
  Json registered = Json::array();
  for (const auto& [type, entry] : registry.entries()) registered.push_back(type);
  Json defs;
  defs["valueText"] = Described(Json{{"type", "string"}, {"minLength", 1}},
                                "a quantity (\"145 bar\") or an expression over parameters (\"PS*0.82\")");
  defs["value"] = Described(Json{{"anyOf", {Json{{"type", "number"}}, Ref("valueText")}}},
                            "a number (SI), a quantity (\"145 bar\") or an expression over parameters (\"PS*0.82\")");
  defs["parameterName"] = Described(Json{{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_]*$"}},
                                    "the name of a text parameter of the netlist or the enclosing subcircuit");
  defs["registeredType"] = Json{{"enum", registered}};
  defs["component"] = ComponentSchema(registry, library);
  defs["strictTexts"] = StrictTextsSchema(registry);
  defs["fluid"] = FluidSchema();
  defs["simulation"] = SimulationSchema();
  defs["metric"] = MetricSchema();
  defs["report"] = ReportSchema();
  defs["subcircuit"] = SubcircuitSchema();
  return defs;
}

}  // namespace

std::string NetlistSchema(const core::Registry& registry, const SchemaOptions& options) {
  const std::vector<Subcircuit> library = LibrarySubcircuits(options.library_dir);
  Json root{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
            {"title", options.subcircuit ? "hydromech subcircuit" : "hydromech netlist"},
            {"description",
             std::string(options.subcircuit ? "A hydromech subcircuit file" : "A hydromech netlist") +
                 " (docs/netlist-format.md), generated by `hydromech schema` from the component declarations. "
                 "Comments (// and /* */) are allowed by the loader: associate the files with JSON with comments "
                 "(jsonc)."}};
  if (options.subcircuit) {
    root["$ref"] = "#/$defs/subcircuit";
  } else {
    root.update(NetlistProperties());
    root["allOf"] = RootConditions(registry);
  }
  root["$defs"] = Defs(registry, library);
  return root.dump(1) + "\n";
}

}  // namespace hydromech::netlists
