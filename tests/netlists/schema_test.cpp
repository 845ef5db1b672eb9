// The netlist JSON Schema (netlists/schema.hpp) against the declarations it is generated from,
// and the "$schema" key an editor reads, which the loader accepts and ignores. Validation of
// every netlist of the repository: schema_test.py (ctest NetlistSchema.*).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/json_access.hpp"
#include "netlists/netlist_keys.hpp"
#include "netlists/schema.hpp"
#include "solvers/simulation_options.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using netlists::Json;

Json Schema() { return netlists::ParseJson(netlists::NetlistSchema(DefaultRegistry()), "schema"); }

std::set<std::string> KeysOf(const Json& properties) {
  std::set<std::string> keys;
  for (const auto& [k, v] : properties.items()) keys.insert(k);
  return keys;
}

TEST(NetlistSchema, DollarSchemaKeyIsAcceptedAndIgnored) {
  const auto net = testing::Load(R"({
    "$schema": "../netlist.schema.json",
    "subcircuits": {"lib.Vol": {"$schema": "../netlist.schema.json#/$defs/subcircuit", "ports": {"a": "vol.a"},
                                "components": {"vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}}}}},
    "components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}},
                   "v": {"type": "lib.Vol"}},
    "connections": [["src.a", "v.a"]]})");
  EXPECT_EQ(net.network->variable_names().size(), 2u);  // the node's pressure and the source's flow
  EXPECT_THROW(testing::Load(R"({"$schemas": "x", "components": {}})"), core::InputError);
}

TEST(NetlistSchema, TopLevelAndSimulationKeysAreTheLoaders) {
  const Json s = Schema();
  EXPECT_EQ(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(KeysOf(s["properties"]), netlists::KeyNames(netlists::NetlistKeys()));
  std::set<std::string> sim;
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) sim.insert(o.key);
  EXPECT_EQ(KeysOf(s["$defs"]["simulation"]["properties"]), sim);
  EXPECT_EQ(s["$defs"]["simulation"]["properties"]["reduce"]["type"], "boolean");
}

TEST(NetlistSchema, EveryTypeHasItsParametersWithUnitDefaultAndBounds) {
  const Json s = Schema();
  const Json& per_type = s["$defs"]["component"]["allOf"];
  size_t found = 0;
  for (const auto& [type, entry] : DefaultRegistry().entries()) {
    for (const Json& branch : per_type) {
      if (branch["if"]["properties"]["type"].value("const", "") != type) continue;
      const Json& params = branch["then"]["properties"]["params"];
      EXPECT_EQ(params["additionalProperties"], false) << type;
      for (const core::ParamDecl& p : entry.declaration->params) {
        ASSERT_TRUE(params["properties"].contains(p.name)) << type << "." << p.name;
        const std::string doc = params["properties"][p.name]["description"];
        EXPECT_NE(doc.find(p.doc), std::string::npos) << type << "." << p.name;
        if (p.kind == core::ParamKind::kReal && !p.unit.empty()) {
          EXPECT_NE(doc.find("[" + p.unit + "]"), std::string::npos) << type << "." << p.name << ": " << doc;
        }
      }
      EXPECT_EQ(params["properties"].size(), entry.declaration->params.size()) << type;
      ++found;
    }
  }
  EXPECT_EQ(found, DefaultRegistry().entries().size());
  const auto params_of = [&](const std::string& type) {
    for (const Json& b : per_type) {
      if (b["if"]["properties"]["type"].value("const", "") == type) return b["then"]["properties"]["params"]["properties"];
    }
    return Json();
  };
  // hydraulic.Volume's V: (0, inf) in SI as a bound on the number; required (no default).
  const Json volume = params_of("hydraulic.Volume");
  EXPECT_EQ(volume["V"]["anyOf"][0]["exclusiveMinimum"], 0.0);
  EXPECT_FALSE(volume["V"].contains("default"));
  EXPECT_NE(volume["V"]["description"].get<std::string>().find("required"), std::string::npos);
  // signal.Table's interpolation: its allowed texts and default.
  const Json table = params_of("signal.Table");
  EXPECT_EQ(table["interpolation"]["default"], "linear");
  EXPECT_EQ(table["interpolation"]["anyOf"][0]["enum"], Json::array({"hold", "linear"}));
  EXPECT_EQ(table["points"]["type"], "array");
}

}  // namespace
}  // namespace hydromech
