#include "netlists/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace hydromech::netlists {

namespace {

class Parser {
 public:
  Parser(const std::string& text, const NameLookup& lookup) : s_(text), lookup_(lookup) {}

  core::Quantity Parse() {
    core::Quantity q = Sum();
    Skip();
    if (pos_ != s_.size()) Fail("unexpected '" + s_.substr(pos_, 1) + "'");
    return q;
  }

 private:
  static constexpr int kMaxNesting = 100;  // parentheses and signs: the parser recurses on each
  static constexpr double kMaxDimensionExponent = 64.0;
  /// One level of recursion, bounded so that "((((...))))" is an error, not a stack overflow.
  struct Nesting {
    explicit Nesting(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxNesting) parser.Fail("nested deeper than " + std::to_string(kMaxNesting) + " levels");
    }
    ~Nesting() { --parser.depth_; }
    Parser& parser;
  };

  [[noreturn]] void Fail(const std::string& why) const {
    throw core::InputError("expected a number or quantity, got \"" + s_ + "\" (" + why + ")");
  }
  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool Eat(char c) {
    Skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  static core::Quantity Combine(const core::Quantity& a, const core::Quantity& b, int sign) {
    core::Quantity r;
    for (size_t i = 0; i < r.dim.exponent.size(); ++i) r.dim.exponent[i] = a.dim.exponent[i] + sign * b.dim.exponent[i];
    r.has_unit = a.has_unit || b.has_unit;
    return r;
  }
  core::Quantity Sum() {
    core::Quantity a = Product();
    for (;;) {
      const bool plus = Eat('+');
      if (!plus && !Eat('-')) return a;
      const core::Quantity b = Product();
      if (a.has_unit && b.has_unit && !(a.dim == b.dim)) {
        Fail("adds " + core::DescribeDimension(a.dim) + " and " + core::DescribeDimension(b.dim));
      }
      a.si = plus ? a.si + b.si : a.si - b.si;
      if (!a.has_unit) a.dim = b.dim;
      a.has_unit = a.has_unit || b.has_unit;
    }
  }
  core::Quantity Product() {
    core::Quantity a = Power();
    for (;;) {
      const bool times = Eat('*');
      if (!times && !Eat('/')) return a;
      const core::Quantity b = Power();
      core::Quantity r = Combine(a, b, times ? 1 : -1);
      r.si = times ? a.si * b.si : a.si / b.si;
      a = r;
    }
  }
  core::Quantity Power() {
    core::Quantity a = Unary();
    if (!Eat('^')) return a;
    const core::Quantity e = Unary();
    if (e.has_unit) Fail("an exponent must be a plain number");
    if (a.has_unit && std::floor(e.si) != e.si) Fail("a quantity with a unit needs a whole exponent");
    core::Quantity r = a;
    r.si = std::pow(a.si, e.si);
    for (int& x : r.dim.exponent) {
      const double d = x * e.si;  // checked before the cast: a double outside int's range is undefined
      if (x != 0 && !(std::abs(d) <= kMaxDimensionExponent)) Fail("the exponent of a unit would exceed 64");
      x = x == 0 ? 0 : static_cast<int>(d);
    }
    return r;
  }
  core::Quantity Unary() {
    const Nesting nesting(*this);
    if (Eat('-')) {
      core::Quantity q = Unary();
      q.si = -q.si;
      return q;
    }
    if (Eat('+')) return Unary();
    return Primary();
  }
  core::Quantity Primary() {
    Skip();
    if (Eat('(')) {
      const Nesting nesting(*this);
      core::Quantity q = Sum();
      if (!Eat(')')) Fail("missing ')'");
      return q;
    }
    if (pos_ >= s_.size()) Fail("unexpected end");
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) Fail("bad number");
      pos_ += static_cast<size_t>(end - begin);
      core::Quantity q;
      q.si = v;
      return WithUnit(q);
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      if (Eat('(')) return Call(name);
      std::optional<core::Quantity> q = lookup_(name);
      if (!q) Fail("no netlist parameter named '" + name + "'");
      return *q;
    }
    Fail("unexpected '" + std::string(1, c) + "'");
  }

  /// A function call after its '(': min and max of two or more values of one dimension
  /// (a bare number fits any), ceil, floor and round of a dimensionless value ("L/(2 m)").
  core::Quantity Call(const std::string& name) {
    const Nesting nesting(*this);
    std::vector<core::Quantity> args{Sum()};
    while (Eat(',')) args.push_back(Sum());
    if (!Eat(')')) Fail("missing ')' after the arguments of " + name);
    const bool extremum = name == "min" || name == "max";
    if (extremum) {
      if (args.size() < 2) Fail(name + " takes two or more values");
      core::Quantity r = args[0];
      for (size_t i = 1; i < args.size(); ++i) {
        const core::Quantity& b = args[i];
        if (r.has_unit && b.has_unit && !(r.dim == b.dim)) {
          Fail(name + " of " + core::DescribeDimension(r.dim) + " and " + core::DescribeDimension(b.dim));
        }
        const bool take = name == "min" ? b.si < r.si : b.si > r.si;
        const core::Dimension dim = r.has_unit ? r.dim : b.dim;
        const bool has_unit = r.has_unit || b.has_unit;
        if (take) r.si = b.si;
        r.dim = dim;
        r.has_unit = has_unit;
      }
      return r;
    }
    if (name != "ceil" && name != "floor" && name != "round") {
      Fail("no function named '" + name + "' (min, max, ceil, floor, round)");
    }
    if (args.size() != 1) Fail(name + " takes one value");
    core::Quantity r = args[0];
    if (!(r.dim == core::Dimension{})) Fail(name + " of " + core::DescribeDimension(r.dim) + ": divide by a unit first");
    r.si = name == "ceil" ? std::ceil(r.si) : name == "floor" ? std::floor(r.si) : std::round(r.si);
    return r;
  }

  /// A number may carry one unit symbol: "0.2 s", "20 bar", "10ms", "2 m^2" (a name after a
  /// number is a unit, never a parameter: "2*N" multiplies, "2 N" is two newtons).
  core::Quantity WithUnit(core::Quantity q) {
    const size_t save = pos_;
    Skip();
    const auto unit_char = [&](size_t i) {
      const auto c = static_cast<unsigned char>(s_[i]);
      return std::isalpha(c) || c == '%' || c >= 0x80;  // letters, %, and UTF-8 (the micro sign)
    };
    size_t end = pos_;
    while (end < s_.size() && unit_char(end)) ++end;
    if (end == pos_) {
      pos_ = save;
      return q;
    }
    if (end < s_.size() && s_[end] == '^') {
      size_t e = end + 1;
      if (e < s_.size() && s_[e] == '-') ++e;
      const size_t digits = e;
      while (e < s_.size() && std::isdigit(static_cast<unsigned char>(s_[e]))) ++e;
      if (e > digits) end = e;
    }
    const std::string symbol = s_.substr(pos_, end - pos_);
    core::Unit u;
    try {
      u = core::ParseUnit(symbol);
    } catch (const core::InputError& e) {
      Fail("unknown unit '" + symbol + "' after a number (a parameter needs '*': 2*N)");
    }
    pos_ = end;
    q.si *= u.scale;
    q.dim = u.dim;
    q.has_unit = true;
    return q;
  }

  const std::string& s_;
  const NameLookup& lookup_;
  size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

core::Quantity EvaluateExpression(const std::string& text, const NameLookup& lookup) {
  return Parser(text, lookup).Parse();
}

core::Quantity EvaluateQuantityOrExpression(const std::string& text, const NameLookup& lookup) {
  try {
    return core::ParseQuantity(text);
  } catch (const core::InputError&) {
    return EvaluateExpression(text, lookup);
  }
}

}  // namespace hydromech::netlists
