// docs/components.md is generated from the declarations (hydromech components
// --markdown): this test fails when a declaration changed and the file was not
// regenerated, so the reference manual cannot drift from the code.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/units.hpp"
#include "netlists/catalog.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

TEST(Catalog, DocsComponentsMdIsGeneratedFromTheDeclarations) {
  std::ifstream in(std::string(HYDROMECH_SOURCE_DIR) + "/docs/components.md");
  ASSERT_TRUE(in) << "docs/components.md is missing";
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_TRUE(file.str() ==
              netlists::CatalogMarkdown(DefaultRegistry(), std::string(HYDROMECH_SOURCE_DIR) + "/netlists/library"))
      << "docs/components.md is stale: regenerate it with\n"
         "  build/bin/hydromech components --markdown > docs/components.md";
}

TEST(Catalog, ComponentsCommandListsTheCaliperSubcircuit) {
  const auto r = testing::RunCli("components");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("brake.CaliperHalf  (subcircuit, netlists/library/caliper_half.json)"), std::string::npos);
}

TEST(Catalog, EveryTypeHasDocPortsAndUnits) {
  for (const auto& [type, entry] : DefaultRegistry().entries()) {
    EXPECT_FALSE(entry.declaration->doc.empty()) << type;
    EXPECT_FALSE(entry.declaration->ports.empty()) << type;
    for (const core::ParamDecl& p : entry.declaration->params) {
      EXPECT_FALSE(p.doc.empty()) << type << "." << p.name;
      if (p.kind == core::ParamKind::kReal && !p.unit.empty()) {
        EXPECT_NO_THROW(core::ParseUnit(p.unit)) << type << "." << p.name << " unit " << p.unit;
      }
    }
  }
}

}  // namespace
}  // namespace hydromech
