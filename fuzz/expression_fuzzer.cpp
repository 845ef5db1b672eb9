// libFuzzer harness: netlists::EvaluateExpression over a few named parameters with
// dimensions (a pressure, a length, a count, a bare number). Only core::InputError may
// leave the parser.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "fuzz/fuzz_support.hpp"
#include "netlists/expression.hpp"

namespace {

using namespace hydromech;

core::Quantity Named(const char* text) { return core::ParseQuantity(text); }

const std::map<std::string, core::Quantity>& Parameters() {
  static const std::map<std::string, core::Quantity> kParameters{
      {"PS", Named("145 bar")}, {"Do", Named("250 mm")}, {"Di", Named("120 mm")}, {"N", Named("8")},
      {"k", Named("10 GN/m")},  {"zero", Named("0")},    {"V", Named("4.44 L")},  {"f", Named("0.5 Hz")},
      {"w", Named("3 rad/s")},  {"tiny", Named("1e-300 m")}, {"huge", Named("1e300 Pa")}};
  return kParameters;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto lookup = [](const std::string& name) -> std::optional<core::Quantity> {
    const auto& p = Parameters();
    if (auto it = p.find(name); it != p.end()) return it->second;
    return std::nullopt;
  };
  try {
    const core::Quantity q = netlists::EvaluateExpression(text, lookup);
    (void)core::DescribeDimension(q.dim);
  } catch (const core::InputError&) {
  } catch (const std::exception& e) {
    fuzz::Finding("expression_fuzzer", e);
  }
  return 0;
}
