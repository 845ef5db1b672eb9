#include "core/units.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "core/errors.hpp"

namespace hydromech::core {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Pound-force per square inch from its exact definition (lbf = 0.45359237 kg x 9.80665 m/s^2,
// in = 0.0254 m), written out so that no rounding of the derivation leaks into the constant.
constexpr double kPsi = 6894.757293168361;
// Exponent magnitudes beyond this cannot yield a finite, non-zero double, so they are
// rejected before integer arithmetic on them could overflow.
constexpr int kMaxDecimalExponent = 100000;

// Position of the angle pseudo-dimension in Dimension::exponent.
constexpr std::size_t kAngleIndex = 5;

constexpr Dimension Dim(int kg, int m, int s, int a = 0, int k = 0, int rad = 0) {
  return Dimension{{kg, m, s, a, k, rad}};
}

// A scale is kept as (numerator / denominator) x 10^exp10 rather than one double, so that
// decimal units (bar, L, cSt, mm^2) can be folded into the exponent of the number's own
// text and the result is the correctly rounded value of e.g. "4.44e-3" for "4.44 L".
struct Scale {
  double numerator = 1.0;
  double denominator = 1.0;
  int exp10 = 0;
};

struct Symbol {
  std::string_view name;
  Scale scale;
  Dimension dim;
  bool prefixable;
};

constexpr Dimension kDimensionless = Dim(0, 0, 0);
constexpr Dimension kMassDim = Dim(1, 0, 0);
constexpr Dimension kLengthDim = Dim(0, 1, 0);
constexpr Dimension kTimeDim = Dim(0, 0, 1);
constexpr Dimension kVolumeDim = Dim(0, 3, 0);
constexpr Dimension kForceDim = Dim(1, 1, -2);
constexpr Dimension kPressureDim = Dim(1, -1, -2);
constexpr Dimension kAngleDim = Dim(0, 0, 0, 0, 0, 1);

constexpr Symbol kSymbols[] = {
    {"1", {}, kDimensionless, false},
    {"%", {1.0, 1.0, -2}, kDimensionless, false},
    // kg is the SI base unit but takes no prefix; prefixes attach to g ("mg", "kg" via g too).
    {"kg", {}, kMassDim, false},
    {"g", {1.0, 1.0, -3}, kMassDim, true},
    {"t", {1.0, 1.0, 3}, kMassDim, false},  // tonne (a skip's "25 t"); no prefixes
    {"m", {}, kLengthDim, true},
    {"s", {}, kTimeDim, true},
    {"min", {60.0, 1.0, 0}, kTimeDim, false},
    {"h", {3600.0, 1.0, 0}, kTimeDim, false},
    {"A", {}, Dim(0, 0, 0, 1), true},
    {"K", {}, Dim(0, 0, 0, 0, 1), true},
    {"N", {}, kForceDim, true},
    {"Pa", {}, kPressureDim, true},
    {"bar", {1.0, 1.0, 5}, kPressureDim, true},
    {"psi", {kPsi, 1.0, 0}, kPressureDim, false},
    {"L", {1.0, 1.0, -3}, kVolumeDim, true},
    {"l", {1.0, 1.0, -3}, kVolumeDim, true},
    {"cc", {1.0, 1.0, -6}, kVolumeDim, false},
    {"St", {1.0, 1.0, -4}, Dim(0, 2, -1), true},
    {"P", {1.0, 1.0, -1}, Dim(1, -1, -1), true},
    {"Hz", {}, Dim(0, 0, -1), true},
    {"rad", {}, kAngleDim, true},
    {"deg", {std::numbers::pi, 180.0, 0}, kAngleDim, false},
    {"rev", {kTwoPi, 1.0, 0}, kAngleDim, false},
    {"rpm", {kTwoPi, 60.0, 0}, Dim(0, 0, -1, 0, 0, 1), false},
    {"W", {}, Dim(1, 2, -3), true},
    {"J", {}, Dim(1, 2, -2), true},
    {"V", {}, Dim(1, 2, -3, -1), true},
    {"Ohm", {}, Dim(1, 2, -3, -2), true},
};

struct Prefix {
  std::string_view name;
  int exp10;
};

// "da" is tried after the one-character prefixes fail, so "dPa" stays deci-pascal.
constexpr Prefix kPrefixes[] = {
    {"p", -12},
    {"n", -9},
    {"u", -6},
    {"\u00B5", -6} /* micro sign */,
    {"\u03BC", -6} /* Greek mu, which looks identical */,
    {"m", -3},
    {"c", -2},
    {"d", -1},
    {"k", 3},
    {"M", 6},
    {"G", 9},
    {"T", 12},
    {"da", 1},
};

struct NamedDimension {
  Dimension dim;
  std::string_view description;
};

constexpr NamedDimension kNamedDimensions[] = {
    {kDimensionless, "dimensionless [1]"},
    {kLengthDim, "length [m]"},
    {Dim(0, 2, 0), "area [m^2]"},
    {kVolumeDim, "volume [m^3]"},
    {kTimeDim, "time [s]"},
    {Dim(0, 0, -1), "frequency [1/s]"},
    {Dim(0, 0, -1, 0, 0, 1), "angular velocity [rad/s]"},
    {Dim(0, 0, -2, 0, 0, 1), "angular acceleration [rad/s^2]"},
    {kMassDim, "mass [kg]"},
    {kForceDim, "force [N]"},
    {kPressureDim, "pressure [Pa]"},
    {Dim(0, 3, -1), "volume flow [m^3/s]"},
    {Dim(1, 0, -1), "damping [N s/m]"},
    {Dim(0, 2, -1), "kinematic viscosity [m^2/s]"},
    {Dim(1, -1, -1), "dynamic viscosity [Pa s]"},
    {Dim(1, -3, 0), "density [kg/m^3]"},
    {Dim(1, 0, -2), "stiffness [N/m]"},
    {Dim(0, 1, -1), "velocity [m/s]"},
    {Dim(0, 1, -2), "acceleration [m/s^2]"},
    {Dim(1, 2, -2), "torque [N m]"},
    {Dim(1, 2, -3), "power [W]"},
    {Dim(1, 2, 0), "moment of inertia [kg m^2]"},
    {Dim(1, 2, -2, 0, 0, -1), "rotary stiffness [N m/rad]"},
    {Dim(1, 2, -1, 0, 0, -1), "rotary damping [N m s/rad]"},
    {Dim(0, 3, 0, 0, 0, -1), "displacement [m^3/rad]"},
    {Dim(-1, 1, 2), "compressibility [1/Pa]"},
    {Dim(-1, 4, 2), "hydraulic capacitance [m^3/Pa]"},
    {Dim(1, -4, -1), "hydraulic resistance [Pa s/m^3]"},
    {Dim(0, 0, 0, 1), "current [A]"},
    {Dim(1, 2, -3, -1), "voltage [V]"},
    {Dim(1, 2, -3, -2), "resistance [Ohm]"},
    {Dim(0, 0, 0, 0, 1), "temperature [K]"},
    {kAngleDim, "angle [rad]"},
};

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::string Quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

// std::from_chars is used instead of strtod because it ignores the C locale, so a
// netlist reads the same under a locale whose decimal separator is ','.
std::optional<double> ParseDecimal(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

const Symbol* FindSymbol(std::string_view name, bool need_prefixable) {
  for (const Symbol& symbol : kSymbols) {
    if (symbol.name == name && (!need_prefixable || symbol.prefixable)) return &symbol;
  }
  return nullptr;
}

// Exact names win over prefixed readings ("min" is a minute, not milli-inch; "Pa" is not
// peta-annum), so a prefix is only considered when the whole name is unknown.
std::optional<std::pair<const Symbol*, int>> ResolveSymbol(std::string_view name) {
  if (const Symbol* symbol = FindSymbol(name, false)) return std::pair{symbol, 0};
  for (const Prefix& prefix : kPrefixes) {
    if (name.size() <= prefix.name.size() || !name.starts_with(prefix.name)) continue;
    if (const Symbol* symbol = FindSymbol(name.substr(prefix.name.size()), true)) {
      return std::pair{symbol, prefix.exp10};
    }
  }
  return std::nullopt;
}

// Parses a unit expression into an exact-as-possible Scale plus a Dimension. Errors are
// reported as "<what> "<written>": <detail>" so ParseUnit and ParseQuantity can each name
// what the user actually wrote (the message is made only on failure: a netlist's values
// are parsed by the hundred thousand).
class UnitParser {
 public:
  UnitParser(std::string_view text, const char* what, std::string_view written)
      : text_(text), what_(what), written_(written) {}

  std::pair<Scale, Dimension> Parse() {
    SkipSpaces();
    if (AtEnd()) Fail("empty unit");
    bool in_denominator = false;
    while (true) {
      ParseFactor(in_denominator);
      const std::size_t before_spaces = pos_;
      SkipSpaces();
      if (AtEnd()) break;
      const char c = text_[pos_];
      if (c == '(' || c == ')') FailParentheses();
      if (c == '*' || c == '/') {
        // Everything after the first '/' is in the denominator: "kg/m s" is kg/(m s).
        if (c == '/') in_denominator = true;
        ++pos_;
        SkipSpaces();
        if (AtEnd()) Fail(std::string("missing factor after '") + c + "'");
      } else if (pos_ == before_spaces) {
        Fail(std::string("unexpected '") + c + "'");
      }
      // Otherwise the factors were separated by whitespace, which multiplies ("Pa s").
    }
    return {scale_, dim_};
  }

 private:
  bool AtEnd() const { return pos_ >= text_.size(); }

  void SkipSpaces() {
    while (!AtEnd() && IsSpace(text_[pos_])) ++pos_;
  }

  static bool IsSymbolChar(char c) {
    return !IsSpace(c) && c != '*' && c != '/' && c != '^' && c != '(' && c != ')';
  }

  void ParseFactor(bool in_denominator) {
    if (text_[pos_] == '(' || text_[pos_] == ')') FailParentheses();
    const std::size_t start = pos_;
    while (!AtEnd() && IsSymbolChar(text_[pos_])) ++pos_;
    const std::string_view name = text_.substr(start, pos_ - start);
    if (name.empty()) Fail(std::string("unexpected '") + text_[pos_] + "'");

    const auto resolved = ResolveSymbol(name);
    if (!resolved) Fail("unknown unit symbol " + Quoted(name));
    const auto [symbol, prefix_exp10] = *resolved;

    int power = 1;
    if (!AtEnd() && text_[pos_] == '^') {
      ++pos_;
      power = ParseExponent(name);
    }
    if (in_denominator) power = -power;
    Apply(*symbol, prefix_exp10, power);
  }

  int ParseExponent(std::string_view name) {
    const std::size_t start = pos_;
    if (!AtEnd() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    while (!AtEnd() && IsDigit(text_[pos_])) ++pos_;
    std::string_view digits = text_.substr(start, pos_ - start);
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    int power = 0;
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), power);
    if (ec != std::errc() || ptr != digits.data() + digits.size() || power > 99 || power < -99) {
      Fail("bad exponent after " + Quoted(std::string(name) + "^"));
    }
    return power;
  }

  void Apply(const Symbol& symbol, int prefix_exp10, int power) {
    // A negative power moves the symbol's numerator into the denominator and vice versa
    // instead of taking a reciprocal, which would round.
    const int magnitude = power < 0 ? -power : power;
    const double up = std::pow(symbol.scale.numerator, magnitude);
    const double down = std::pow(symbol.scale.denominator, magnitude);
    if (power >= 0) {
      scale_.numerator *= up;
      scale_.denominator *= down;
    } else {
      scale_.numerator *= down;
      scale_.denominator *= up;
    }
    scale_.exp10 += power * (symbol.scale.exp10 + prefix_exp10);
    for (std::size_t i = 0; i < dim_.exponent.size(); ++i) {
      dim_.exponent[i] += power * symbol.dim.exponent[i];
    }
  }

  [[noreturn]] void Fail(const std::string& detail) const {
    throw InputError(std::string(what_) + Quoted(written_) + ": " + detail);
  }

  [[noreturn]] void FailParentheses() const {
    Fail(
        "parentheses are not supported; everything after the first '/' is in the "
        "denominator");
  }

  std::string_view text_;
  const char* what_;  // a literal
  std::string_view written_;
  std::size_t pos_ = 0;
  Scale scale_;
  Dimension dim_;
};

double PowerOfTen(int exp10) {
  // Through the decimal parser so 10^-3 is the double nearest 0.001, like the literal 1e-3.
  return ParseDecimal("1e" + std::to_string(exp10)).value_or(exp10 < 0 ? 0.0 : HUGE_VAL);
}

void AppendExponent(std::string& out, std::string_view symbol, int exponent) {
  if (exponent == 0) return;
  if (out.size() > 1) out += ' ';
  out += symbol;
  if (exponent != 1) out += "^" + std::to_string(exponent);
}

/// Successful parses, per thread: a large netlist repeats a few texts ("0.1 L", a declared
/// "m^3") hundreds of thousands of times, and a parse costs some hundred nanoseconds against
/// a lookup's tens. Failures are not kept (they throw). Bounded: cleared when full.
template <class Value>
class ParseMemo {
 public:
  template <class Parse>
  Value Get(std::string_view text, Parse&& parse) {
    key_.assign(text);
    if (const auto it = values_.find(key_); it != values_.end()) return it->second;
    const Value v = parse(text);
    if (values_.size() >= kCapacity) values_.clear();
    values_.emplace(key_, v);
    return v;
  }

 private:
  static constexpr std::size_t kCapacity = 4096;
  std::unordered_map<std::string, Value> values_;
  std::string key_;
};

Unit ParseUnitText(std::string_view text) {
  const auto [scale, dim] = UnitParser(Trim(text), "invalid unit ", text).Parse();
  const double factor = PowerOfTen(scale.exp10) * scale.numerator / scale.denominator;
  // A unit's powers (psi^99) can overflow its scale: an error, not NaN or inf.
  if (!std::isfinite(factor) || factor == 0.0) throw InputError("invalid unit " + Quoted(text) + ": scale out of range");
  return Unit{factor, dim};
}

Quantity ParseQuantityText(std::string_view text) {
  const std::string_view trimmed = Trim(text);
  constexpr const char* kWhat = "expected a number or quantity, got ";
  const auto context = [&] { return kWhat + Quoted(text); };
  auto fail = [&context]() { throw InputError(context()); };

  // Split the number into mantissa and decimal exponent by hand (C syntax: sign, digits,
  // optional fraction, optional e/E exponent) so a unit's power of ten can be added to the
  // exponent before the single correctly rounded conversion.
  std::size_t pos = 0;
  std::string mantissa;
  if (pos < trimmed.size() && (trimmed[pos] == '+' || trimmed[pos] == '-')) {
    if (trimmed[pos] == '-') mantissa += '-';
    ++pos;
  }
  const std::size_t int_start = pos;
  while (pos < trimmed.size() && IsDigit(trimmed[pos])) ++pos;
  const std::string_view int_digits = trimmed.substr(int_start, pos - int_start);
  std::string_view frac_digits;
  if (pos < trimmed.size() && trimmed[pos] == '.') {
    const std::size_t frac_start = ++pos;
    while (pos < trimmed.size() && IsDigit(trimmed[pos])) ++pos;
    frac_digits = trimmed.substr(frac_start, pos - frac_start);
  }
  if (int_digits.empty() && frac_digits.empty()) fail();
  mantissa += int_digits.empty() ? std::string("0") : std::string(int_digits);
  if (!frac_digits.empty()) mantissa += "." + std::string(frac_digits);

  long long exp10 = 0;
  if (pos < trimmed.size() && (trimmed[pos] == 'e' || trimmed[pos] == 'E')) {
    // Only an exponent if digits follow; otherwise the 'e' would start a unit symbol.
    std::size_t exp_pos = pos + 1;
    bool negative = false;
    if (exp_pos < trimmed.size() && (trimmed[exp_pos] == '+' || trimmed[exp_pos] == '-')) {
      negative = trimmed[exp_pos] == '-';
      ++exp_pos;
    }
    if (exp_pos < trimmed.size() && IsDigit(trimmed[exp_pos])) {
      while (exp_pos < trimmed.size() && IsDigit(trimmed[exp_pos])) {
        exp10 = std::min<long long>(exp10 * 10 + (trimmed[exp_pos] - '0'), kMaxDecimalExponent + 1);
        ++exp_pos;
      }
      if (negative) exp10 = -exp10;
      pos = exp_pos;
    }
  }

  const std::string_view unit_text = Trim(trimmed.substr(pos));
  Quantity quantity;
  Scale scale;
  if (!unit_text.empty()) {
    const auto parsed = UnitParser(unit_text, kWhat, text).Parse();
    scale = parsed.first;
    quantity.dim = parsed.second;
    quantity.has_unit = true;
  }
  exp10 += scale.exp10;
  if (exp10 > kMaxDecimalExponent || exp10 < -kMaxDecimalExponent) {
    throw InputError(context() + ": number out of range");
  }
  const auto value = ParseDecimal(mantissa + "e" + std::to_string(exp10));
  if (!value) throw InputError(context() + ": number out of range");
  quantity.si = *value * scale.numerator / scale.denominator;
  if (!std::isfinite(quantity.si)) throw InputError(context() + ": number out of range");  // psi^99/psi^99
  return quantity;
}

}  // namespace

Unit ParseUnit(std::string_view text) {
  thread_local ParseMemo<Unit> memo;
  return memo.Get(text, ParseUnitText);
}

Quantity ParseQuantity(std::string_view text) {
  thread_local ParseMemo<Quantity> memo;
  return memo.Get(text, ParseQuantityText);
}

double ToSi(const Quantity& q, const Unit& target, std::string_view original_text) {
  // A bare number is already in the SI unit of whatever it is assigned to.
  if (!q.has_unit) return q.si;

  Dimension q_without_angle = q.dim;
  Dimension target_without_angle = target.dim;
  q_without_angle.exponent[kAngleIndex] = 0;
  target_without_angle.exponent[kAngleIndex] = 0;
  const int angle_difference = target.dim.exponent[kAngleIndex] - q.dim.exponent[kAngleIndex];

  // Angles are dimensionless in SI; the rad exponent only tells cycles (Hz, 1/s) from
  // radians (rad/s), so a difference of one is the 2 pi between a cycle and a radian.
  if (q_without_angle == target_without_angle) {
    if (angle_difference == 0) return q.si;
    if (angle_difference == 1) return q.si * kTwoPi;
    if (angle_difference == -1) return q.si / kTwoPi;
  }
  std::string message =
      "expected " + DescribeDimension(target.dim) + ", got " + DescribeDimension(q.dim);
  if (!original_text.empty()) message += " (" + Quoted(original_text) + ")";
  throw InputError(message);
}

double DisplayScale(std::string_view display, std::string_view si) {
  const Unit d = ParseUnit(display);
  if (si.empty()) return d.scale;
  Quantity one;
  one.si = d.scale;
  one.dim = d.dim;
  one.has_unit = true;
  return ToSi(one, ParseUnit(si), display);
}

std::string DescribeDimension(const Dimension& dim) {
  for (const NamedDimension& named : kNamedDimensions) {
    if (named.dim == dim) return std::string(named.description);
  }
  static constexpr std::string_view kBaseSymbols[] = {"kg", "m", "s", "A", "K", "rad"};
  std::string out = "[";
  for (std::size_t i = 0; i < dim.exponent.size(); ++i) {
    AppendExponent(out, kBaseSymbols[i], dim.exponent[i]);
  }
  return out + "]";
}

std::string RoundTripText(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace hydromech::core
