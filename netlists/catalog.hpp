#pragma once
// The component reference generated from the declarations: `hydromech
// components` (text or JSON) and docs/components.md.
#include <string>

#include "core/registry.hpp"

namespace hydromech::netlists {

std::string CatalogText(const core::Registry& registry);
std::string CatalogJson(const core::Registry& registry);
std::string CatalogMarkdown(const core::Registry& registry);

}  // namespace hydromech::netlists
