// The JSON boundary (issue 10, item 5): values of the wrong type, numbers out of range,
// cycles and nesting of subcircuits and "extends" are bad input: exit code 2 and a
// message naming the JSON path, never "internal error" (exit 1), a solver failure
// (exit 3) or a crash. Each case is the reproducer of a finding.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "core/errors.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

struct BoundaryCase {
  const char* name;
  std::map<std::string, std::string> files;  // written to a temporary folder; "test.json" is run
  std::string expected;                       // a part of the message
  std::string args = "";                      // more arguments of `hydromech run`
};

void PrintTo(const BoundaryCase& c, std::ostream* os) { *os << c.name; }

std::string Circuit(const std::string& components, const std::string& connections, const std::string& more = "") {
  return R"({"components": {)" + components + R"(}, "connections": [)" + connections +
         R"(], "simulation": {"t_end": 0.1, "output_interval": 0.01, "init": "given"})" + more + "}";
}

const std::string kSrc = R"("src": {"type": "hydraulic.PressureSource", "params": {"p": "10 bar"}})";
const std::string kRes = R"("r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}})";
const std::string kVol = R"("vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}})";
const std::string kValid = Circuit(kSrc + "," + kRes + "," + kVol, R"(["src.a", "r.a"], ["r.b", "vol.a"])");
const std::string kSource = HYDROMECH_SOURCE_DIR;

std::string Extends(const std::string& base, const std::string& rest = "") {
  return R"({"extends": ")" + base + "\"" + rest + "}";
}

std::vector<BoundaryCase> Cases() {
  return {
      {"number_overflow", {{"test.json", R"({"name": 1e999})"}}, "test.json: name: number overflow parsing '1e999'"},
      {"number_overflow_in_array",
       {{"test.json", Circuit(kSrc + "," + kVol, R"(["src.a", "vol.a"])", R"(, "outputs": ["vol.a.p", -1e400])")}},
       "test.json: outputs[1]: number overflow"},
      {"duplicate_key",
       {{"test.json", R"({"components": {"src": {"type": "hydraulic.Tank"}, "v": {}, "src": {"type": "hydraulic.Tank"}}})"}},
       "test.json: components.src: the key appears twice in its object"},
      {"duplicate_key_in_a_large_object",  // found when the object closes, not by a scan
       {{"test.json", [] {
          std::string comps;
          for (int i = 0; i < 40; ++i) comps += "\"t" + std::to_string(i) + "\": {\"type\": \"hydraulic.Tank\"}, ";
          return R"({"components": {)" + comps + R"("t17": {"type": "hydraulic.Tank"}}})";
        }()}},
       "test.json: components.t17: the key appears twice in its object"},
      {"duplicate_key_in_an_array_element",
       {{"test.json", R"({"outputs": [{"name": "a", "var": "x"}, {"name": "b", "name": "c"}]})"}},
       "test.json: outputs[1].name: the key appears twice in its object"},
      {"deep_nesting", {{"test.json", R"({"notes": )" + std::string(200, '[') + std::string(200, ']') + "}"}},
       "test.json: notes[0][0][0]"},
      {"extends_connection_is_a_string",
       {{"base.json", kValid}, {"test.json", Extends("base.json", R"(, "connections": ["src.a"])")}},
       R"(connections[0]: expected a list of "instance.port" strings, got "src.a")"},
      {"extends_connections_not_a_list",
       {{"base.json", kValid}, {"test.json", Extends("base.json", R"(, "connections": {"a": 1})")}},
       "connections: expected an array of lists of \"instance.port\", got an object"},
      {"extends_base_connections_bad",
       {{"base.json", R"({"components": {}, "connections": [[1]]})"}, {"test.json", Extends("base.json")}},
       R"(base.json: connections[0][0]: expected "instance.port", got 1)"},
      {"extends_disconnect_not_a_string",
       {{"base.json", kValid}, {"test.json", Extends("base.json", R"(, "disconnect": [{"a": 1}])")}},
       R"(disconnect[0]: expected "instance.port", got an object)"},
      {"extends_components_array",
       {{"base.json", kValid}, {"test.json", Extends("base.json", R"(, "components": [1])")}},
       "components: expected an object, got an array"},
      {"extends_not_a_string", {{"test.json", R"({"extends": 3})"}}, "extends: expected the path of a netlist, got 3"},
      {"output_name_not_a_string",
       {{"test.json", Circuit(kSrc + "," + kVol, R"(["src.a", "vol.a"])", R"(, "outputs": [{"var": "vol.a.p", "name": 1}])")}},
       "outputs[0].name: expected a string, got 1"},
      {"fluid_not_a_string",
       {{"test.json", Circuit(kSrc + R"(, "vol": {"type": "hydraulic.Volume", "fluid": 1, "params": {"V": "1 L"}})",
                              R"(["src.a", "vol.a"])")}},
       "components.vol.fluid: expected the name of a fluid, got 1"},
      {"subcircuit_port_not_a_string",
       {{"test.json", R"({"subcircuits": {"S": {"ports": {"p": 1}, "components": {)" + kVol + R"(}}},
                         "components": {"s": {"type": "S"}, )" + kSrc + R"(}, "connections": [["src.a", "s.p"]]})"}},
       R"(subcircuits.S.ports.p: expected "instance.port", got 1)"},
      {"subcircuit_parameters_not_an_object",
       {{"test.json", R"({"subcircuits": {"S": {"parameters": [1], "components": {}}}, "components": {"s": {"type": "S"}}})"}},
       "subcircuits.S.parameters: expected an object {name: default}, got an array"},
      {"subcircuits_not_an_object", {{"test.json", R"({"subcircuits": 1, "components": {}})"}},
       "subcircuits: expected an object {type name: definition or file}, got 1"},
      {"params_not_an_object",
       {{"test.json", Circuit(kSrc + R"(, "vol": {"type": "hydraulic.Volume", "params": "V"})", R"(["src.a", "vol.a"])")}},
       "components.vol.params: expected an object, got \"V\""},
      {"real_parameter_an_object",
       {{"test.json", Circuit(kSrc + R"(, "vol": {"type": "hydraulic.Volume", "params": {"V": {"x": 1}}})",
                              R"(["src.a", "vol.a"])")}},
       "components.vol.params.V: expected a number or quantity, got an object"},
      {"expression_not_finite",
       {{"test.json", R"({"parameters": {"big": "1e300*1e300"}, "components": {}})"}},
       R"(parameters.big: expected a finite value, got "1e300*1e300" = inf)"},
      {"expression_nested_too_deeply",
       {{"test.json", R"({"parameters": {"x": 1, "y": ")" + std::string(300, '(') + "x" + std::string(300, ')') +
                          R"("}, "components": {}})"}},
       "(nested deeper than 100 levels)"},
      {"expression_unit_exponent_out_of_range",
       {{"test.json", R"({"parameters": {"x": "1 m", "y": "x^1e300"}, "components": {}})"}},
       "parameters.y: expected a number or quantity, got \"x^1e300\" (the exponent of a unit would exceed 64)"},
      {"name_not_a_string", {{"test.json", R"({"name": [], "components": {}})"}},
       "name: expected a string, got an empty array"},
      {"simulation_reduce_not_a_bool",
       {{"test.json", R"({"components": {)" + kSrc + "," + kVol +
                          R"(}, "connections": [["src.a", "vol.a"]], "simulation": {"reduce": "yes"}})"}},
       R"(simulation.reduce: expected true or false, got "yes")"},
      {"count_1e300_on_the_brake_stand",
       {{"test.json", Extends(kSource + "/netlists/reduced_brake_system.json",
                              R"(, "components": {"stand": {"count": 1e300}})")}},
       "components.stand.count: expected a whole number from 1 to 1000000, got 1e+300"},
      {"count_fractional",
       {{"test.json", Circuit(kSrc + R"(, "vol": {"type": "hydraulic.Volume", "count": 2.5, "params": {"V": "1 L"}})",
                              R"(["src.a", "vol.a"])")}},
       "components.vol.count: expected a whole number from 1 to 1000000, got 2.5"},
      {"nested_counts_multiply_beyond_the_limit",
       {{"test.json", R"({"subcircuits": {"S": {"components": {)" +
                          std::string(R"("vol": {"type": "hydraulic.Volume", "count": 1000, "params": {"V": "1 L"}})") +
                          R"(}}}, "components": {"s": {"type": "S", "count": 10000}}})"}},
       "subcircuits.S(s).components.vol.count: the multiplicity 1e+07"},
      {"integer_parameter_1e10",
       {{"test.json", Circuit(R"("s": {"type": "mechanical.DiscSpringStack",
                                    "params": {"Do": "125 mm", "Di": "64 mm", "h0": "2.6 mm", "t": "8 mm", "Nd": 1e10}},
                                    "f": {"type": "mechanical.Fixed"})",
                              R"(["s.a", "f.flange"])")}},
       "components.s.params.Nd: must lie in [1, 10000], got 1e+10"},
      {"subcircuit_contains_itself",
       {{"test.json", R"({"subcircuits": {"S": {"components": {"x": {"type": "S"}}}}, "components": {"s": {"type": "S"}}})"}},
       "subcircuits.S(s).components.x.type: subcircuit S contains itself (S -> S)"},
      {"subcircuits_contain_each_other",
       {{"test.json", R"({"subcircuits": {"A": {"components": {"b": {"type": "B"}}},
                                           "B": {"components": {"a": {"type": "A"}}}},
                         "components": {"top": {"type": "A"}}})"}},
       "subcircuits.B(top.b).components.a.type: subcircuit A contains itself (A -> B -> A)"},
      {"extends_itself", {{"test.json", Extends("test.json")}},
       "extends: a cycle of netlists extending each other (test.json -> test.json)"},
      {"extends_cycle",
       {{"test.json", Extends("b.json")}, {"b.json", Extends("test.json")}},
       "b.json: extends: a cycle of netlists extending each other (test.json -> b.json -> test.json)"},
      {"extends_nested_too_deeply",
       [] {
         std::map<std::string, std::string> files{{"test.json", Extends("e1.json")}};
         for (int i = 1; i < 12; ++i) files["e" + std::to_string(i) + ".json"] = Extends("e" + std::to_string(i + 1) + ".json");
         files["e12.json"] = kValid;
         return files;
       }(),
       "extends: nested deeper than 8 levels (test.json -> e1.json -> e2.json"},
      {"extends_error_in_the_middle_file",
       {{"test.json", Extends("mid.json")},
        {"mid.json", Extends("base.json", R"(, "connections": [["src.a"], "r.b"])")},
        {"base.json", kValid}},
       R"(mid.json: connections[1]: expected a list of "instance.port" strings, got "r.b")"},
      {"extends_a_device", {{"test.json", Extends("/dev/zero")}}, "extends: cannot read /dev/zero (a device, not a file)"},
      {"subcircuit_file_a_directory", {{"test.json", R"({"subcircuits": {"S": "."}, "components": {}})"}},
       "subcircuits.S: cannot read ./. (a directory)"},
      {"set_value_overflow", {{"test.json", kValid}}, R"(components.vol.params.V: expected a finite value, got "1e999" = inf)",
       "--set vol.V=1e999"},
      {"set_on_a_null_component", {{"test.json", R"({"components": {"x": null}})"}},
       "--set x.p: components.x: expected an object with \"type\", got null", "--set x.p=1"},
  };
}

class JsonBoundary : public ::testing::TestWithParam<BoundaryCase> {};

TEST_P(JsonBoundary, BadInputExitCode2WithTheJsonPath) {
  const BoundaryCase& c = GetParam();
  testing::TempDir dir;
  for (const auto& [name, text] : c.files) dir.Write(name, text);
  const testing::CliResult r = testing::RunCli("run test.json -o out.csv --quiet " + c.args, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(c.expected), std::string::npos) << "expected \"" << c.expected << "\" in:\n" << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/out.csv"));
}

INSTANTIATE_TEST_SUITE_P(Findings, JsonBoundary, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BoundaryCase>& info) { return std::string(info.param.name); });

// Nested "extends" that are valid still load: the chain's own subcircuit paths and merges.
TEST(JsonBoundary, NestedExtendsWithinTheLimitLoad) {
  testing::TempDir dir;
  dir.Write("base.json", kValid);
  dir.Write("mid.json", Extends("base.json", R"(, "parameters": {"P": "5 bar"})"));
  const std::string top = dir.Write("top.json", Extends("mid.json", R"(, "components": {"src": {"params": {"p": "P"}}})"));
  const auto net = netlists::LoadNetlistFile(top, {}, DefaultRegistry());
  EXPECT_EQ(net.network->size(), 3);
}

}  // namespace
}  // namespace hydromech
