#include "netlists/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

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
      return q;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      std::optional<core::Quantity> q = lookup_(name);
      if (!q) Fail("no netlist parameter named '" + name + "'");
      return *q;
    }
    Fail("unexpected '" + std::string(1, c) + "'");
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

}  // namespace hydromech::netlists
