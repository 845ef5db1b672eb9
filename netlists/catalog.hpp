#pragma once
// The component reference generated from the declarations: `hydromech
// components` (text or JSON) and docs/components.md.
#include <string>

#include "core/registry.hpp"

namespace hydromech::netlists {

/// library_dir: a folder of subcircuit files (netlists/library) listed after the
/// component types; empty for none.
std::string CatalogText(const core::Registry& registry, const std::string& library_dir = "");
std::string CatalogJson(const core::Registry& registry, const std::string& library_dir = "");
std::string CatalogMarkdown(const core::Registry& registry, const std::string& library_dir = "");

}  // namespace hydromech::netlists
