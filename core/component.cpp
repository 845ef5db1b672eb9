#include "core/component.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/registry.hpp"

namespace hydromech::core {

bool IsPhysical(Domain d) { return d != Domain::kSignalIn && d != Domain::kSignalOut; }

const char* DomainName(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return "hydraulic";
    case Domain::kTranslational: return "translational";
    case Domain::kRotational: return "rotational";
    case Domain::kSignalIn: return "signal input";
    case Domain::kSignalOut: return "signal output";
  }
  return "?";
}

const char* AcrossName(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return "p";
    case Domain::kTranslational: return "s";
    case Domain::kRotational: return "phi";
    default: return "u";
  }
}

const char* ThroughName(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return "q";
    case Domain::kTranslational: return "f";
    case Domain::kRotational: return "tau";
    default: return "";
  }
}

const char* AcrossUnit(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return "Pa";
    case Domain::kTranslational: return "m";
    case Domain::kRotational: return "rad";
    default: return "1";
  }
}

const char* ThroughUnit(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return "m^3/s";
    case Domain::kTranslational: return "N";
    case Domain::kRotational: return "N m";
    default: return "";
  }
}

double AcrossNominal(Domain d) {
  switch (d) {
    case Domain::kHydraulic: return 1e5;     // a bar
    case Domain::kTranslational: return 1e-3;  // a millimetre
    default: return 1.0;
  }
}

ComponentBase::ComponentBase(const Declaration& decl, const Parameters& params)
    : decl_(&decl), name_(params.instance()), vars_(decl.vars), connected_(decl.ports.size(), false) {}

namespace {
template <typename M>
const auto& Lookup(const M& map, const std::string& name, const Parameters& p) {
  auto it = map.find(name);
  if (it == map.end()) p.Fail(name, "parameter is not set (internal: not declared with this kind)");
  return it->second;
}
}  // namespace

double Parameters::Real(const std::string& name) const { return Lookup(reals_, name, *this).value; }

int Parameters::Integer(const std::string& name) const {
  // The range is checked before the cast: converting a double outside int's range is undefined.
  constexpr double kLo = std::numeric_limits<int>::min(), kHi = std::numeric_limits<int>::max();
  const double v = Real(name);
  if (!(v >= kLo && v <= kHi) || std::floor(v) != v) {
    std::ostringstream s;
    s << "expected a whole number from " << std::numeric_limits<int>::min() << " to "
      << std::numeric_limits<int>::max() << ", got " << v;
    Fail(name, s.str());
  }
  return static_cast<int>(v);
}

const std::string& Parameters::Text(const std::string& name) const { return Lookup(texts_, name, *this).value; }

const core::Table& Parameters::TableValue(const std::string& name) const {
  return Lookup(tables_, name, *this).value;
}

bool Parameters::Given(const std::string& name) const {
  if (auto it = reals_.find(name); it != reals_.end()) return it->second.given;
  if (auto it = texts_.find(name); it != texts_.end()) return it->second.given;
  if (auto it = tables_.find(name); it != tables_.end()) return it->second.given;
  return false;
}

void Parameters::Fail(const std::string& name, const std::string& message) const {
  throw InputError(path_ + ".params." + name + ": " + message);
}

void Registry::Insert(const Declaration& decl, Factory create) {
  entries_[decl.type] = Entry{&decl, std::move(create)};
}

const Registry::Entry* Registry::Find(const std::string& type) const {
  auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

}  // namespace hydromech::core

namespace hydromech::core {

namespace {
std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

Parameters BuildParameters(const Declaration& decl, const std::string& instance, const std::string& path,
                           const GivenValues& given, const Fluid& fluid) {
  Parameters p(instance, path);
  p.SetFluid(fluid);
  const auto known = [&](const std::string& name) {
    for (const ParamDecl& d : decl.params) {
      if (d.name == name) return true;
    }
    return false;
  };
  const auto check_known = [&](const std::string& name) {
    if (known(name)) return;
    std::string names;
    for (const ParamDecl& d : decl.params) names += " " + d.name;
    throw InputError(path + ".params." + name + ": " + decl.type + " has no parameter '" + name +
                     "' (it has:" + names + ")");
  };
  for (const auto& [name, v] : given.reals) check_known(name);
  for (const auto& [name, v] : given.texts) check_known(name);
  for (const auto& [name, v] : given.tables) check_known(name);
  for (const ParamDecl& d : decl.params) {
    const std::string where = path + ".params." + d.name;
    switch (d.kind) {
      case ParamKind::kReal: {
        auto it = given.reals.find(d.name);
        if (it == given.reals.end()) {
          if (given.texts.count(d.name) || given.tables.count(d.name)) {
            throw InputError(where + ": expected a number or quantity in " + d.unit);
          }
          if (std::isnan(d.default_value) && !d.optional) {
            throw InputError(where + ": missing required parameter (" + d.doc + ", " + d.unit + ")");
          }
          p.SetReal(d.name, d.default_value, false);
          break;
        }
        const double v = it->second;
        if (!std::isfinite(v)) throw InputError(where + ": expected a finite value");
        if (v < d.lo || v > d.hi) {
          throw InputError(where + ": " + FormatNumber(v) + " " + d.unit + " is outside the admissible range [" +
                           FormatNumber(d.lo) + ", " + FormatNumber(d.hi) + "] " + d.unit);
        }
        p.SetReal(d.name, v, true);
        break;
      }
      case ParamKind::kText: {
        auto it = given.texts.find(d.name);
        if (it == given.texts.end()) {
          if (given.reals.count(d.name) || given.tables.count(d.name)) throw InputError(where + ": expected a string");
          p.SetText(d.name, d.default_text, false);
        } else {
          p.SetText(d.name, it->second, true);
        }
        break;
      }
      case ParamKind::kTable: {
        auto it = given.tables.find(d.name);
        if (it == given.tables.end()) {
          if (given.reals.count(d.name) || given.texts.count(d.name)) {
            throw InputError(where + ": expected an array of rows, e.g. [[0, 1], [1, 2]]");
          }
          if (d.default_text.empty() && !d.optional) throw InputError(where + ": missing required parameter (" + d.doc + ")");
          p.SetTable(d.name, {}, false);
        } else {
          p.SetTable(d.name, it->second, true);
        }
        break;
      }
    }
  }
  return p;
}

}  // namespace hydromech::core
