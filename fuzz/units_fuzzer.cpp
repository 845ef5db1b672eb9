// libFuzzer harness: everything core/units.hpp exposes. The input is a quantity for
// ParseQuantity and, after the first '|', a unit for ParseUnit; the quantity is then
// converted with ToSi to the parsed unit and to a few declared units, and its dimension
// described. Only core::InputError may leave these functions.
//
// HYDROMECH_FUZZ_FINITE=1 in the environment also requires that a quantity or unit that
// parses has a finite, non-NaN SI value (off by default: "1 psi^99/psi^99" parses as NaN
// today, docs/fuzzing.md).
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

using namespace hydromech;

const bool kRequireFinite = std::getenv("HYDROMECH_FUZZ_FINITE") != nullptr;

void CheckFinite(double v, const char* what) {
  if (kRequireFinite && !std::isfinite(v)) fuzz::Finding("units_fuzzer", what);
}

void Convert(const core::Quantity& q, const core::Unit& target, std::string_view text) {
  try {
    (void)core::ToSi(q, target, text);
  } catch (const core::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t bar = input.find('|');
  const std::string quantity_text = input.substr(0, bar);
  const std::string unit_text = bar == std::string::npos ? std::string() : input.substr(bar + 1);
  static const core::Unit kDeclared[] = {core::ParseUnit("Pa"), core::ParseUnit("m^3/s"), core::ParseUnit("rad/s"),
                                         core::ParseUnit("1"), core::ParseUnit("N m s/rad")};
  try {
    if (!unit_text.empty()) {
      try {
        const core::Unit u = core::ParseUnit(unit_text);
        CheckFinite(u.scale, "ParseUnit accepted a unit whose scale is not finite");
        (void)core::DescribeDimension(u.dim);
        const core::Quantity q = core::ParseQuantity(quantity_text);
        Convert(q, u, quantity_text);
      } catch (const core::InputError&) {
      }
    }
    const core::Quantity q = core::ParseQuantity(quantity_text);
    CheckFinite(q.si, "ParseQuantity accepted a quantity whose SI value is not finite");
    (void)core::DescribeDimension(q.dim);
    for (const core::Unit& u : kDeclared) Convert(q, u, quantity_text);
  } catch (const core::InputError&) {
  } catch (const std::exception& e) {
    fuzz::Finding("units_fuzzer", e);
  }
  return 0;
}
