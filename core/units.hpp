#pragma once
// Units and quantities. Every parameter is declared with an SI unit string;
// netlists may write values with any unit of the same dimension.
#include <array>
#include <string>
#include <string_view>

namespace hydromech::core {

/// Exponents of the base dimensions kg, m, s, A, K and the angle pseudo-dimension rad.
struct Dimension {
  std::array<int, 6> exponent{};  // kg, m, s, A, K, rad
  bool operator==(const Dimension&) const = default;
};

struct Unit {
  double scale = 1.0;  // SI value of one unit
  Dimension dim;
};

/// A parsed value: its SI magnitude and dimension. has_unit is false for a bare number,
/// which is taken as SI in whatever unit it is assigned to.
struct Quantity {
  double si = 0.0;
  Dimension dim;
  bool has_unit = false;
};

/// Parses a unit expression: "Pa", "bar", "m^3/s", "L/min", "kN/mm", "Pa s", "N*m", "1", "%".
/// Throws InputError on an unknown symbol.
Unit ParseUnit(std::string_view text);

/// Parses "145 bar", "145bar", "4.44 L", "-0.02", "1e-3 m^3". Throws InputError.
Quantity ParseQuantity(std::string_view text);

/// The value of q in SI for a target declared with unit `target` (e.g. "Pa").
/// A bare number is returned as is. A dimension mismatch throws InputError
/// "expected <pressure [Pa]>, got <length [m]> (\"3 mm\")". Angle rule: a
/// difference of one in the rad exponent converts cycles to radians (Hz -> rad/s: x 2 pi).
double ToSi(const Quantity& q, const Unit& target, std::string_view original_text = {});

/// The SI value of one `display` unit for a value whose SI unit is `si` ("bar" for "Pa":
/// 1e5); a value in SI divided by it reads in the display unit. `si` empty (a signal, whose
/// unit the framework does not know): the display unit's own SI scale. Throws InputError
/// on an unknown unit or a dimension mismatch.
double DisplayScale(std::string_view display, std::string_view si);

/// The shortest of %.15g, %.16g, %.17g that reads back as v: lossless and short ("2e-11",
/// "125", "0.30000000000000004").
std::string RoundTripText(double v);

/// "pressure [Pa]", "volume flow [m^3/s]", "[kg m^-1 s^-2]" for a dimension without a common name.
std::string DescribeDimension(const Dimension& dim);

}  // namespace hydromech::core
