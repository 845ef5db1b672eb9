// The two ways a netlist is read (netlists/loader.cpp): the top circuit built while the text
// is parsed (LoadNetlistStreamed, the usual case), and the document first (LoadNetlistDocument,
// for "extends", a --set of a component, an unusual order, and to name bad input). Both must
// build the same network; LoadNetlistText picks between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/loader.hpp"

namespace hydromech {
namespace {

using netlists::LoadedNetlist;

std::string Source(const std::string& file) { return std::string(HYDROMECH_SOURCE_DIR) + "/" + file; }

std::string Dir(const std::string& file) { return std::filesystem::path(Source(file)).parent_path().string(); }

// The same network: unknowns, their names, nominal values and kinds, the instances, the
// start values and the residual there (bit for bit), the outputs and the simulation span.
void ExpectSameNetwork(const LoadedNetlist& a, const LoadedNetlist& b, const std::string& what) {
  const core::Network& x = *a.network;
  const core::Network& y = *b.network;
  ASSERT_EQ(x.size(), y.size()) << what;
  EXPECT_EQ(x.variable_names(), y.variable_names()) << what;
  EXPECT_EQ(x.nominal(), y.nominal()) << what;
  EXPECT_EQ(x.differential(), y.differential()) << what;
  EXPECT_EQ(x.num_instances(), y.num_instances()) << what;
  EXPECT_EQ(x.nnz(), y.nnz()) << what;
  const int n = x.size();
  std::vector<double> y0(n), yp0(n), y1(n), yp1(n), f0(n), f1(n);
  x.Start(y0.data(), yp0.data());
  y.Start(y1.data(), yp1.data());
  EXPECT_EQ(y0, y1) << what;
  x.Residual(0.0, y0.data(), yp0.data(), f0.data());
  y.Residual(0.0, y1.data(), yp1.data(), f1.data());
  for (int r = 0; r < n; ++r) {
    EXPECT_TRUE(f0[r] == f1[r] || (std::isnan(f0[r]) && std::isnan(f1[r]))) << what << ": residual row " << r;
  }
  ASSERT_EQ(a.outputs.size(), b.outputs.size()) << what;
  for (size_t k = 0; k < a.outputs.size(); ++k) {
    EXPECT_EQ(a.outputs[k].name, b.outputs[k].name) << what;
    EXPECT_EQ(a.outputs[k].scale, b.outputs[k].scale) << what;
  }
  EXPECT_EQ(a.simulation.t_end, b.simulation.t_end) << what;
  EXPECT_EQ(a.simulation.rtol, b.simulation.rtol) << what;
  EXPECT_EQ(a.name, b.name) << what;
}

std::string Read(const std::string& file) { return netlists::ReadFile(Source(file), "test"); }

TEST(StreamedLoad, TakesTheLibraryNetlistsAndBuildsWhatTheDocumentBuilds) {
  // (the other netlists of the library extend one of these: the document's way)
  for (const std::string file : {"netlists/reduced_brake_system.json", "netlists/plant/mine_hoist.json",
                                 "examples/charge_volume.json"}) {
    const std::string text = Read(file);
    std::string consumed = text;
    auto streamed = netlists::LoadNetlistStreamed(consumed, Source(file), {}, DefaultRegistry(), Dir(file));
    ASSERT_TRUE(streamed.has_value()) << file << ": not in the usual order, or not taken";
    EXPECT_TRUE(consumed.empty()) << file << ": the text is released once taken";
    const LoadedNetlist document = netlists::LoadNetlistDocument(text, Source(file), {}, DefaultRegistry(), Dir(file));
    ExpectSameNetwork(*streamed, document, file);
  }
}

// A chain with its sections in a given order; `extra` adds top-level members at the end.
std::string Chain(const std::vector<std::string>& order, const std::string& extra = "") {
  const std::string parts[] = {
      R"("parameters": {"P": "100 bar"})",
      R"("fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}})",
      R"("components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
          "r1": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
          "v1": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
          "r2": {"type": "hydraulic.LaminarRestriction", "params": {"G": 2e-11}},
          "v2": {"type": "hydraulic.Volume", "params": {"V": "2 L"}}})",
      R"("connections": [["src.a", "r1.a"], ["r1.b", "v1.a", "r2.a"], ["r2.b", "v2.a"]])",
      R"("outputs": [{"name": "p2", "var": "v2.a.p", "unit": "bar"}])"};
  const std::vector<std::string> keys{"parameters", "fluids", "components", "connections", "outputs"};
  std::string s = "{";
  for (const std::string& k : order) {
    const auto at = std::find(keys.begin(), keys.end(), k) - keys.begin();
    s += (s.size() > 1 ? ", " : "") + parts[at];
  }
  return s + extra + "}";
}

const std::vector<std::string> kUsual{"parameters", "fluids", "components", "connections", "outputs"};

TEST(StreamedLoad, LeavesAnUnusualOrderAndComponentOverridesToTheDocument) {
  const LoadedNetlist usual = netlists::LoadNetlistText(Chain(kUsual), "usual", {}, DefaultRegistry());
  struct Case {
    std::string what;
    std::string text;
    std::vector<netlists::Override> overrides;
    bool streamed;
  };
  const std::vector<Case> cases{
      {"the usual order", Chain(kUsual), {}, true},
      {"a netlist parameter set", Chain(kUsual), {{"P", "100 bar"}}, true},
      {"the connections first", Chain({"connections", "parameters", "fluids", "components", "outputs"}), {}, true},
      {"the parameters last", Chain({"fluids", "components", "connections", "outputs", "parameters"}), {}, false},
      {"the fluids after the components", Chain({"parameters", "components", "fluids", "connections", "outputs"}), {},
       false},
      {"a component set", Chain(kUsual), {{"r1.G", "1e-11"}}, false},
  };
  for (const Case& c : cases) {
    std::string text = c.text;
    bool streamed = false;
    try {
      streamed = netlists::LoadNetlistStreamed(text, c.what, c.overrides, DefaultRegistry()).has_value();
    } catch (const core::InputError&) {  // a name defined further on: LoadNetlistText reads the document
    }
    EXPECT_EQ(streamed, c.streamed) << c.what;
    ExpectSameNetwork(netlists::LoadNetlistText(c.text, c.what, c.overrides, DefaultRegistry()), usual, c.what);
    ExpectSameNetwork(netlists::LoadNetlistDocument(c.text, c.what, c.overrides, DefaultRegistry()), usual, c.what);
  }
}

// The message of the InputError that `load` throws.
template <typename Load>
std::string ErrorOf(const Load& load) {
  try {
    load();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(loaded)";
}

// Bad input is named as the document names it, in the document's order: the first error.
TEST(StreamedLoad, BadInputIsNamedAsTheDocumentNamesIt) {
  std::string bad_component = Chain(kUsual);
  bad_component.replace(bad_component.find("\"G\": 2e-11"), 10, "\"G\": \"2 bar\"");
  std::string repeated = Chain(kUsual);
  repeated.replace(repeated.find("\"r2\":"), 5, "\"r1\":");
  std::string bad_port = Chain(kUsual);
  bad_port.replace(bad_port.find("\"r2.b\""), 6, "\"r2.c\"");
  const std::vector<std::pair<std::string, std::string>> cases{
      {bad_component, "components.r2.params.G"},
      {Chain(kUsual, R"(, "simulaton": {})"), "simulaton: unknown key"},  // after a component error would be
      {bad_component.substr(0, bad_component.size() - 1) + R"(, "simulaton": {}})", "simulaton: unknown key"},
      {repeated, "the key appears twice"},
      {bad_port, "has no port 'c'"},
      {Chain(kUsual, R"(, "parameters": {"Q": 1})"), "the key appears twice"},
  };
  for (const auto& c : cases) {
    const std::string& text = c.first;  // a name of its own: clang's lambdas cannot capture a structured binding
    const std::string& expected = c.second;
    const std::string error = ErrorOf([&] { netlists::LoadNetlistText(text, "bad", {}, DefaultRegistry()); });
    EXPECT_NE(error.find(expected), std::string::npos) << error;
    EXPECT_EQ(error, ErrorOf([&] { netlists::LoadNetlistDocument(text, "bad", {}, DefaultRegistry()); }));
  }
}

}  // namespace
}  // namespace hydromech
