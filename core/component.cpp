#include "core/component.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <sstream>

#include "core/registry.hpp"
#include "core/suggest.hpp"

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

namespace {

int PortIndex(const Declaration& decl, const std::string& name) {
  for (size_t k = 0; k < decl.ports.size(); ++k) {
    if (decl.ports[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

int ParamIndex(const Declaration& decl, const std::string& name) {
  for (size_t k = 0; k < decl.params.size(); ++k) {
    if (decl.params[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

// "Q_rated, I_rated and I_lin"; an input as "the connected input 'area'" (or, as advice,
// "connect the input 'area'").
std::string Describe(const Declaration& decl, const std::vector<std::string>& set, bool advice = false) {
  std::string s;
  for (size_t k = 0; k < set.size(); ++k) {
    s += k == 0 ? "" : (k + 1 == set.size() ? " and " : ", ");
    if (PortIndex(decl, set[k]) < 0) {
      s += set[k];
    } else {
      s += (advice ? "connect the input '" : "the connected input '") + set[k] + "'";
    }
  }
  return s;
}

std::string DescribeAll(const Declaration& decl, const Alternatives& g) {
  std::string s;
  for (size_t k = 0; k < g.sets.size(); ++k) s += (k == 0 ? "" : ", or ") + Describe(decl, g.sets[k], true);
  return s;
}

// The sets of group g that are given (`given(member)`: a parameter set in the netlist, an
// input connected). A set given in part, or two sets, is an InputError naming the path.
template <typename Given>
std::vector<int> ChosenSets(const Declaration& decl, const Alternatives& g, const Given& given,
                            const std::string& path) {
  std::vector<int> chosen;
  std::vector<std::string> missing;  // of the first set given in part
  for (size_t k = 0; k < g.sets.size(); ++k) {
    std::vector<std::string> absent;
    bool any = false;
    for (const std::string& m : g.sets[k]) {
      const std::optional<bool> v = given(m);  // nullopt: not known yet (a connection)
      any |= v.value_or(false);
      if (v.has_value() && !*v) absent.push_back(m);
    }
    if (!any) continue;
    chosen.push_back(static_cast<int>(k));
    if (chosen.size() == 1) missing = absent;
  }
  if (chosen.size() > 1) {
    throw ParameterError(path, g.sets[chosen[0]][0],
                         "give " + DescribeAll(decl, g) + ", not both " + Describe(decl, g.sets[chosen[0]]) + " and " +
                             Describe(decl, g.sets[chosen[1]]));
  }
  if (!missing.empty()) {
    throw ParameterError(path, missing[0],
                         "needed together with " + Describe(decl, g.sets[chosen[0]]) + " (give " + DescribeAll(decl, g) + ")");
  }
  return chosen;
}

bool NamesAPort(const Declaration& decl, const Alternatives& g) {
  for (const auto& set : g.sets) {
    for (const std::string& m : set) {
      if (PortIndex(decl, m) >= 0) return true;
    }
  }
  return false;
}

void CheckNone(const Declaration& decl, const Alternatives& g, const std::string& path) {
  if (g.required) throw ParameterError(path, g.sets[0][0], "give " + DescribeAll(decl, g));
}

}  // namespace

ComponentBase::ComponentBase(const Declaration& decl, const Parameters& params)
    : decl_(&decl), name_(params.instance()), vars_(decl.vars),
      path_(params.path() == "components." + params.instance() ? std::string() : params.path()) {
  if (decl.ports.size() > kMaxFlags || decl.params.size() > kMaxFlags) {
    throw InternalError(decl.type + ": more than " + std::to_string(kMaxFlags) + " ports or parameters");
  }
  const std::string where = path();
  const auto given = [&](const std::string& m) -> std::optional<bool> {
    if (PortIndex(decl, m) >= 0) return std::nullopt;
    const bool is_given = params.Given(m);
    if (const int k = ParamIndex(decl, m); is_given && k >= 0) given_alternatives_ |= Bit(k);
    return is_given;
  };
  for (const Alternatives& g : decl.alternatives) {
    if (ChosenSets(decl, g, given, where).empty() && !NamesAPort(decl, g)) CheckNone(decl, g, where);
  }
}

void ComponentBase::LocalJacobians(double t, bool left, const double* modes, const double* y, const double* yp,
                                   double* dy, double* dyp, Jet* work, Jet* f) const {
  const int n = num_locals();
  for (int c0 = 0; c0 < 2 * n; c0 += kDualWidth) {
    EvalJets(t, left, modes, y, yp, 1.0, 1.0, c0, n, work, f);
    for (int c = c0; c < std::min(2 * n, c0 + kDualWidth); ++c) {
      double* out = c < n ? dy + c : dyp + (c - n);
      for (int r = 0; r < n; ++r) out[static_cast<size_t>(r) * n] = f[r].d[c - c0];
    }
  }
}

void ComponentBase::CheckAlternatives() const {
  const std::string where = path();
  const auto given = [&](const std::string& m) -> std::optional<bool> {
    if (const int port = PortIndex(*decl_, m); port >= 0) return Connected(port);
    const int k = ParamIndex(*decl_, m);
    return k >= 0 && (given_alternatives_ & Bit(k)) != 0;
  };
  for (const Alternatives& g : decl_->alternatives) {
    if (ChosenSets(*decl_, g, given, where).empty()) CheckNone(*decl_, g, where);
  }
}

bool ParamDecl::required() const {
  if (optional) return false;
  if (kind == ParamKind::kText) return false;  // a text always has its default (possibly "")
  if (kind == ParamKind::kTable) return default_text.empty();
  return std::isnan(default_value);
}

bool ParamDecl::Admits(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string ParamDecl::RangeText() const {
  if (!std::isfinite(lo) && !std::isfinite(hi)) return "";
  std::ostringstream s;
  s << (lo_open || !std::isfinite(lo) ? "(" : "[");
  if (std::isfinite(lo)) s << lo; else s << "-inf";
  s << ", ";
  if (std::isfinite(hi)) s << hi; else s << "inf";
  s << (hi_open || !std::isfinite(hi) ? ")" : "]");
  return s.str();
}

void CheckDeclaration(const Declaration& decl) {
  const auto fail = [&](const std::string& what) { throw InternalError(decl.type + ": " + what); };
  for (size_t k = 0; k < decl.ports.size(); ++k) {
    if (decl.ports[k].index >= 0 && decl.ports[k].index != static_cast<int>(k)) {
      fail("port handle '" + decl.ports[k].name + "' has index " + std::to_string(decl.ports[k].index) +
           " but is declared at place " + std::to_string(k));
    }
  }
  for (size_t k = 0; k < decl.vars.size(); ++k) {
    if (decl.vars[k].index >= 0 && decl.vars[k].index != static_cast<int>(k)) {
      fail("variable handle '" + decl.vars[k].name + "' is out of place");
    }
  }
  for (size_t k = 0; k < decl.modes.size(); ++k) {
    if (decl.modes[k].index >= 0 && decl.modes[k].index != static_cast<int>(k)) {
      fail("mode handle '" + decl.modes[k].name + "' is out of place");
    }
  }
  for (const Alternatives& g : decl.alternatives) {
    for (const auto& set : g.sets) {
      if (set.empty()) fail("an alternative with no parameter");
      for (const std::string& m : set) {
        bool found = PortIndex(decl, m) >= 0 && decl.ports[PortIndex(decl, m)].optional;
        for (const ParamDecl& d : decl.params) found |= d.name == m && (d.optional || d.kind == ParamKind::kTable);
        if (!found) fail("alternative '" + m + "' is neither an optional parameter nor an optional input");
      }
    }
  }
}

template <typename V>
const Parameters::Entry<V>& Parameters::Lookup(const Entries<V>& entries, const std::string& name) const {
  const Entry<V>* e = FindEntry(entries, name);
  if (e == nullptr) Fail(name, "parameter is not set (internal: not declared with this kind)");
  return *e;
}

double Parameters::Real(const std::string& name) const { return Lookup(reals_, name).value; }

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

const std::string& Parameters::Text(const std::string& name) const { return Lookup(texts_, name).value; }

const core::Table& Parameters::TableValue(const std::string& name) const { return Lookup(tables_, name).value; }

bool Parameters::Given(const std::string& name) const {
  if (const auto* e = FindEntry(reals_, name)) return e->given;
  if (const auto* e = FindEntry(texts_, name)) return e->given;
  if (const auto* e = FindEntry(tables_, name)) return e->given;
  return false;
}

void Parameters::Fail(const std::string& name, const std::string& message) const {
  throw ParameterError(path_, name, message);
}

void Registry::Insert(const Declaration& decl, Factory create) {
  CheckDeclaration(decl);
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

// "must be positive, got -2 m^3", "must lie in (0.8, 1), got 0.75".
std::string OutOfRange(const ParamDecl& d, double v) {
  const std::string unit = d.unit == "1" || d.unit.empty() ? "" : " " + d.unit;
  const std::string got = ", got " + FormatNumber(v) + unit;
  if (d.lo == 0.0 && !std::isfinite(d.hi)) return (d.lo_open ? "must be positive" : "must not be negative") + got;
  return "must lie in " + d.RangeText() + unit + got;
}

}  // namespace

const std::shared_ptr<const Fluid>& DefaultFluid() {
  static const std::shared_ptr<const Fluid> kDefault = std::make_shared<const Fluid>();
  return kDefault;
}

Parameters BuildParameters(const Declaration& decl, const std::string& instance, const std::string& path,
                           const GivenValues& given, const Fluid& fluid) {
  return BuildParameters(decl, instance, path, given, std::make_shared<const Fluid>(fluid));
}

Parameters BuildParameters(const Declaration& decl, const std::string& instance, const std::string& path,
                           const GivenValues& given, std::shared_ptr<const Fluid> fluid) {
  Parameters p(instance, path);
  p.SetFluid(std::move(fluid));
  const auto check_known = [&](const std::string& name) {
    if (ParamIndex(decl, name) >= 0) return;
    std::string names;
    std::vector<std::string> candidates;
    for (const ParamDecl& d : decl.params) names += " " + d.name, candidates.push_back(d.name);
    throw InputError(path + ".params." + name + ": " + decl.type + " has no parameter '" + name + "'" +
                     DidYouMean(name, candidates) + " (it has:" + names + ")");
  };
  for (const auto& [name, v] : given.reals) check_known(name);
  for (const auto& [name, v] : given.texts) check_known(name);
  for (const auto& [name, v] : given.tables) check_known(name);
  for (const ParamDecl& d : decl.params) {
    const std::string where = path + ".params." + d.name;
    switch (d.kind) {
      case ParamKind::kReal:
      case ParamKind::kInteger: {
        auto it = given.reals.find(d.name);
        if (it == given.reals.end()) {
          if (given.texts.count(d.name) || given.tables.count(d.name)) {
            throw InputError(where + ": expected a number or quantity in " + d.unit);
          }
          if (d.required()) throw InputError(where + ": missing required parameter (" + d.doc + ", " + d.unit + ")");
          p.SetReal(d.name, d.default_value, false);
          break;
        }
        const double v = it->second;
        if (!std::isfinite(v)) throw InputError(where + ": expected a finite value");
        if (d.kind == ParamKind::kInteger && std::floor(v) != v) {
          throw InputError(where + ": expected a whole number, got " + FormatNumber(v));
        }
        if (!d.Admits(v)) throw InputError(where + ": " + OutOfRange(d, v));
        p.SetReal(d.name, v, true);
        break;
      }
      case ParamKind::kText: {
        auto it = given.texts.find(d.name);
        if (it == given.texts.end()) {
          if (given.reals.count(d.name) || given.tables.count(d.name)) throw InputError(where + ": expected a string");
          p.SetText(d.name, d.default_text, false);
        } else {
          if (!d.allowed.empty() && std::find(d.allowed.begin(), d.allowed.end(), it->second) == d.allowed.end()) {
            std::string list;
            for (const std::string& a : d.allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
            throw InputError(where + ": expected one of " + list + ", got \"" + it->second + "\"");
          }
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
