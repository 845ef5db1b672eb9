#include "netlists/catalog.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/json_access.hpp"

namespace hydromech::netlists {

std::string ParamDefaultText(const core::ParamDecl& p) {
  if (p.kind == core::ParamKind::kText) return p.default_text.empty() ? "required" : "\"" + p.default_text + "\"";
  if (p.kind == core::ParamKind::kTable) return p.optional ? "optional" : "required";
  if (std::isnan(p.default_value)) return p.optional ? "optional" : "required";
  std::ostringstream s;
  s << p.default_value;
  return s.str();
}

std::string ParamAdmissibleText(const core::ParamDecl& p) {
  std::string a = p.RangeText();
  if (p.kind == core::ParamKind::kInteger) a = "whole" + (a.empty() ? std::string() : ", " + a);
  for (size_t k = 0; k < p.allowed.size(); ++k) a += (k == 0 ? "" : " or ") + ("\"" + p.allowed[k] + "\"");
  return a;
}

std::string AlternativesText(const core::Alternatives& g) {
  std::string s = g.required ? "give one of: " : "give at most one of: ";
  for (size_t k = 0; k < g.sets.size(); ++k) {
    s += k == 0 ? "" : "; ";
    for (size_t m = 0; m < g.sets[k].size(); ++m) s += (m == 0 ? "" : " + ") + g.sets[k][m];
  }
  return s;
}

std::string PortKindText(const core::PortDecl& p) {
  std::string k = core::DomainName(p.domain);
  if (core::IsPhysical(p.domain)) {
    k += std::string(" (") + core::AcrossName(p.domain) + " [" + core::AcrossUnit(p.domain) + "], " +
         core::ThroughName(p.domain) + " [" + core::ThroughUnit(p.domain) + "])";
  }
  if (p.optional) k += ", optional";
  return k;
}

namespace {

std::string KindName(core::ParamKind k) {
  switch (k) {
    case core::ParamKind::kReal: return "real";
    case core::ParamKind::kInteger: return "integer";
    case core::ParamKind::kText: return "text";
    case core::ParamKind::kTable: return "table";
  }
  return "?";
}

/// One subcircuit file through the checked accessors (a core::InputError for a malformed one).
Subcircuit ReadSubcircuit(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const Json j = ParseJson(text.str(), path.string());
  ExpectObject(j, path.string(), "a JSON object (a subcircuit)");
  Subcircuit sc;
  sc.file = path.filename().string();
  sc.name = OptionalString(j, "name", "", path.stem().string());
  sc.description = OptionalString(j, "description", "");
  for (const auto& [k, v] : OptionalObject(j, "ports", "").items()) sc.ports.emplace_back(k, ExpectString(v, "ports." + k));
  for (const auto& [k, v] : OptionalObject(j, "parameters", "").items()) {
    sc.parameters.emplace_back(k, v.is_string() ? v.get<std::string>() : Describe(v));
  }
  return sc;
}

}  // namespace

std::vector<Subcircuit> LibrarySubcircuits(const std::string& dir) {
  std::vector<Subcircuit> out;
  if (dir.empty() || !std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    try {
      out.push_back(ReadSubcircuit(entry.path()));
    } catch (const core::InputError&) {
      // Skipped: `hydromech run` names the problem when a netlist uses the file.
    }
  }
  std::sort(out.begin(), out.end(), [](const Subcircuit& a, const Subcircuit& b) { return a.name < b.name; });
  return out;
}

std::string CatalogText(const core::Registry& registry, const std::string& library_dir) {
  std::ostringstream s;
  for (const auto& [type, entry] : registry.entries()) {
    const core::Declaration& d = *entry.declaration;
    s << type << "\n  " << d.doc << "\n  ports:\n";
    for (const core::PortDecl& p : d.ports) s << "    " << p.name << "  " << PortKindText(p) << "  " << p.doc << "\n";
    if (!d.params.empty()) s << "  parameters:\n";
    for (const core::ParamDecl& p : d.params) {
      const std::string a = ParamAdmissibleText(p);
      s << "    " << p.name << " [" << (p.unit.empty() ? "-" : p.unit) << "] = " << ParamDefaultText(p)
        << (a.empty() ? "" : " in " + a) << "  " << p.doc << "\n";
    }
    for (const core::Alternatives& g : d.alternatives) s << "    (" << AlternativesText(g) << ")\n";
    if (!d.vars.empty()) s << "  variables:\n";
    for (const core::VarDecl& v : d.vars) s << "    " << v.name << " [" << v.unit << "]  " << v.doc << "\n";
    if (d.uses_fluid) s << "  uses the netlist's fluid (\"fluid\": name)\n";
    s << "\n";
  }
  for (const Subcircuit& sc : LibrarySubcircuits(library_dir)) {
    s << sc.name << "  (subcircuit, netlists/library/" << sc.file << ")\n  " << sc.description << "\n  ports:\n";
    for (const auto& [k, v] : sc.ports) s << "    " << k << "  -> " << v << "\n";
    s << "  parameters:\n";
    for (const auto& [k, v] : sc.parameters) s << "    " << k << " = " << v << "\n";
    s << "\n";
  }
  return s.str();
}

std::string CatalogJson(const core::Registry& registry, const std::string& library_dir) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const auto& [type, entry] : registry.entries()) {
    const core::Declaration& d = *entry.declaration;
    nlohmann::ordered_json c;
    c["type"] = type;
    c["doc"] = d.doc;
    c["uses_fluid"] = d.uses_fluid;
    c["ports"] = nlohmann::ordered_json::array();
    for (const core::PortDecl& p : d.ports) {
      nlohmann::ordered_json j{{"name", p.name}, {"domain", core::DomainName(p.domain)}, {"doc", p.doc},
                               {"optional", p.optional}};
      if (core::IsPhysical(p.domain)) {
        j["across"] = {{"name", core::AcrossName(p.domain)}, {"unit", core::AcrossUnit(p.domain)}};
        j["through"] = {{"name", core::ThroughName(p.domain)}, {"unit", core::ThroughUnit(p.domain)}};
      }
      c["ports"].push_back(j);
    }
    c["parameters"] = nlohmann::ordered_json::array();
    for (const core::ParamDecl& p : d.params) {
      nlohmann::ordered_json j{{"name", p.name}, {"unit", p.unit}, {"doc", p.doc}};
      j["kind"] = KindName(p.kind);
      const bool number = p.kind == core::ParamKind::kReal || p.kind == core::ParamKind::kInteger;
      if (number && !std::isnan(p.default_value)) j["default"] = p.default_value;
      if (p.kind == core::ParamKind::kText && !p.default_text.empty()) j["default"] = p.default_text;
      j["required"] = ParamDefaultText(p) == "required";
      if (std::isfinite(p.lo)) j[p.lo_open ? "above" : "min"] = p.lo;
      if (std::isfinite(p.hi)) j[p.hi_open ? "below" : "max"] = p.hi;
      if (!p.allowed.empty()) j["allowed"] = p.allowed;
      c["parameters"].push_back(j);
    }
    c["alternatives"] = nlohmann::ordered_json::array();
    for (const core::Alternatives& g : d.alternatives) c["alternatives"].push_back({{"sets", g.sets}, {"required", g.required}});
    c["variables"] = nlohmann::ordered_json::array();
    for (const core::VarDecl& v : d.vars) {
      c["variables"].push_back({{"name", v.name}, {"unit", v.unit}, {"doc", v.doc}, {"nominal", v.nominal}});
    }
    all.push_back(c);
  }
  for (const Subcircuit& sc : LibrarySubcircuits(library_dir)) {
    nlohmann::ordered_json c{{"type", sc.name}, {"subcircuit", "netlists/library/" + sc.file}, {"doc", sc.description}};
    c["ports"] = nlohmann::ordered_json::array();
    for (const auto& [k, v] : sc.ports) c["ports"].push_back({{"name", k}, {"inner", v}});
    c["parameters"] = nlohmann::ordered_json::array();
    for (const auto& [k, v] : sc.parameters) c["parameters"].push_back({{"name", k}, {"default", v}});
    all.push_back(c);
  }
  return all.dump(2) + "\n";
}

std::string CatalogMarkdown(const core::Registry& registry, const std::string& library_dir) {
  std::ostringstream s;
  s << "# Component reference\n\n"
    << "Generated from the component declarations by `hydromech components --markdown`; do not edit by hand.\n"
    << "Units are SI; netlists may give any unit of the same dimension (`\"145 bar\"`).\n\n";
  for (const auto& [type, entry] : registry.entries()) s << "- [`" << type << "`](#" << [&type = type] {
      std::string a;
      for (char ch : type) {
        if (std::isalnum(static_cast<unsigned char>(ch))) a += static_cast<char>(std::tolower(ch));
      }
      return a;
    }() << ")\n";
  for (const auto& [type, entry] : registry.entries()) {
    const core::Declaration& d = *entry.declaration;
    s << "\n## " << type << "\n\n" << d.doc << "\n\n";
    if (d.uses_fluid) s << "Uses the netlist's fluid definition (`\"fluid\": \"name\"`).\n\n";
    s << "| port | domain | description |\n|---|---|---|\n";
    for (const core::PortDecl& p : d.ports) s << "| `" << p.name << "` | " << PortKindText(p) << " | " << p.doc << " |\n";
    if (!d.params.empty()) {
      s << "\n| parameter | unit | default | admissible | description |\n|---|---|---|---|---|\n";
      for (const core::ParamDecl& p : d.params) {
        s << "| `" << p.name << "` | " << (p.unit.empty() ? "-" : p.unit) << " | " << ParamDefaultText(p) << " | "
          << ParamAdmissibleText(p) << " | " << p.doc << " |\n";
      }
      for (const core::Alternatives& g : d.alternatives) s << "\nParameters: " << AlternativesText(g) << ".\n";
    }
    if (!d.vars.empty()) {
      s << "\n| variable | unit | description |\n|---|---|---|\n";
      for (const core::VarDecl& v : d.vars) s << "| `" << v.name << "` | " << v.unit << " | " << v.doc << " |\n";
    }
  }
  const std::vector<Subcircuit> subs = LibrarySubcircuits(library_dir);
  if (!subs.empty()) s << "\n# Subcircuits (netlists/library)\n";
  for (const Subcircuit& sc : subs) {
    s << "\n## " << sc.name << "\n\n" << sc.description << " File `netlists/library/" << sc.file
      << "`; use it with `\"subcircuits\": {\"" << sc.name << "\": \"library/" << sc.file << "\"}`.\n\n";
    s << "| port | inner port |\n|---|---|\n";
    for (const auto& [k, v] : sc.ports) s << "| `" << k << "` | `" << v << "` |\n";
    s << "\n| parameter | default |\n|---|---|\n";
    for (const auto& [k, v] : sc.parameters) s << "| `" << k << "` | " << v << " |\n";
  }
  return s.str();
}

}  // namespace hydromech::netlists
