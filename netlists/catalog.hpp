#pragma once
// The component reference generated from the declarations: `hydromech
// components` (text or JSON) and docs/components.md.
#include <string>
#include <utility>
#include <vector>

#include "core/declaration.hpp"
#include "core/registry.hpp"

namespace hydromech::netlists {

/// A parameter's default as the reference shows it: a number (SI), "\"text\"", "required" or "optional".
std::string ParamDefaultText(const core::ParamDecl& p);
/// What values a parameter admits ("(0, inf)", "whole, [1, inf)", "\"hold\" or \"linear\""); "" when anything goes.
std::string ParamAdmissibleText(const core::ParamDecl& p);
/// "give one of: A; d; area" (alternative parameterisations of a declaration).
std::string AlternativesText(const core::Alternatives& g);
/// A port's domain with its across and through variables: "hydraulic (p [Pa], q [m^3/s])".
std::string PortKindText(const core::PortDecl& p);

/// A subcircuit file of a library folder as the reference lists it.
struct Subcircuit {
  std::string file, name, description;
  std::vector<std::pair<std::string, std::string>> ports, parameters;  // name -> inner port, default
};

/// The subcircuit files of a library folder, sorted by name; unreadable or malformed files are skipped.
std::vector<Subcircuit> LibrarySubcircuits(const std::string& dir);

/// library_dir: a folder of subcircuit files (netlists/library) listed after the
/// component types; empty for none.
std::string CatalogText(const core::Registry& registry, const std::string& library_dir = "");
std::string CatalogJson(const core::Registry& registry, const std::string& library_dir = "");
std::string CatalogMarkdown(const core::Registry& registry, const std::string& library_dir = "");

}  // namespace hydromech::netlists
