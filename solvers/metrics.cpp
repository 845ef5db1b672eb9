#include "solvers/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/expression.hpp"

namespace hydromech::solvers {

namespace {

using Kind = MetricSpec::Kind;
using Status = MetricResult::Status;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

core::Dimension TimeDimension() { return core::ParseUnit("s").dim; }
core::Dimension FrequencyDimension() { return core::ParseUnit("Hz").dim; }
const core::Dimension kNoDimension{};

/// Names an expression may use: t0, t_end, the metrics so far, the netlist's parameters.
class Names {
 public:
  Names(const std::map<std::string, core::Quantity>& parameters, double t0, double t_end)
      : parameters_(parameters) {
    Set("t0", {t0, TimeDimension(), true});
    Set("t_end", {t_end, TimeDimension(), true});
  }
  void Set(const std::string& name, core::Quantity q) { own_[name] = q; }
  std::optional<core::Quantity> Find(const std::string& name) const {
    if (auto it = own_.find(name); it != own_.end()) return it->second;
    if (auto it = parameters_.find(name); it != parameters_.end()) return it->second;
    return std::nullopt;
  }

 private:
  const std::map<std::string, core::Quantity>& parameters_;
  std::map<std::string, core::Quantity> own_;
};

/// The field's SI value, checked against a dimension (a bare number is SI of any dimension).
double Field(const MetricSpec& m, const char* key, const std::string& text, const Names& names,
             const core::Dimension* dim) {
  core::Quantity q;
  try {
    q = netlists::EvaluateQuantityOrExpression(text, [&](const std::string& n) { return names.Find(n); });
  } catch (const core::InputError& e) {
    throw core::InputError(m.path + "." + key + ": " + e.what());
  }
  if (dim != nullptr && q.has_unit && !(q.dim == *dim)) {
    throw core::InputError(m.path + "." + key + ": expected " + core::DescribeDimension(*dim) + ", got " +
                           core::DescribeDimension(q.dim) + " (\"" + text + "\")");
  }
  return q.si;
}

double Interpolate(const std::vector<double>& t, const std::vector<double>& x, double tq) {
  if (tq <= t.front()) return x.front();
  if (tq >= t.back()) return x.back();
  const size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), tq) - t.begin());
  const double dt = t[i] - t[i - 1];
  return dt > 0.0 ? x[i - 1] + (x[i] - x[i - 1]) * (tq - t[i - 1]) / dt : x[i];
}

/// dx/dt on the output grid: central differences inside, one-sided at the ends.
std::vector<double> Differentiate(const std::vector<double>& t, const std::vector<double>& x) {
  const size_t n = t.size();
  std::vector<double> d(n, 0.0);
  for (size_t i = 0; i < n && n > 1; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    const double dt = t[b] - t[a];
    d[i] = dt > 0.0 ? (x[b] - x[a]) / dt : 0.0;
  }
  return d;
}

/// The samples inside [from, to] with the interpolated values at both ends.
struct Window {
  std::vector<double> t, x;
};
Window Cut(const std::vector<double>& t, const std::vector<double>& x, double from, double to) {
  Window w;
  w.t.push_back(from);
  w.x.push_back(Interpolate(t, x, from));
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] > from && t[i] < to) {
      w.t.push_back(t[i]);
      w.x.push_back(x[i]);
    }
  }
  w.t.push_back(to);
  w.x.push_back(Interpolate(t, x, to));
  return w;
}

double Integral(const Window& w) {
  double s = 0.0;
  for (size_t i = 1; i < w.t.size(); ++i) s += 0.5 * (w.x[i] + w.x[i - 1]) * (w.t[i] - w.t[i - 1]);
  return s;
}

/// The first time in the window where x crosses the level in the direction (linear
/// between samples); the window's start when it starts beyond the level; NaN if never.
double Crossing(const Window& w, double level, int direction) {
  const auto beyond = [&](double v) { return direction > 0 ? v >= level : direction < 0 ? v <= level : false; };
  if (beyond(w.x.front())) return w.t.front();
  for (size_t i = 1; i < w.t.size(); ++i) {
    const double a = w.x[i - 1] - level, b = w.x[i] - level;
    const bool up = a < 0.0 && b >= 0.0, down = a > 0.0 && b <= 0.0;
    if ((direction >= 0 && up) || (direction <= 0 && down)) {
      return w.t[i - 1] + (w.t[i] - w.t[i - 1]) * (a / (a - b));
    }
  }
  return kNaN;
}

struct Bounds {
  double from, to;
};

Bounds WindowOf(const MetricSpec& m, const Series& s, const Names& names) {
  const core::Dimension time = TimeDimension();
  const double from = m.from.empty() ? s.t.front() : Field(m, "from", m.from, names, &time);
  const double to = m.to.empty() ? s.t.back() : Field(m, "to", m.to, names, &time);
  return {from, to};
}

std::string Describe(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// A resonance: of the poles at the operating point, the complex one (Im p > 0) of the lowest
/// natural frequency with zeta < max_zeta and f_n >= f_min; its f_n, or its zeta for "value":
/// "zeta". The fields are evaluated (and so checked) before the poles are asked for.
double Resonance(const MetricSpec& m, const Names& names, const PolesAt& poles_at, std::string& note) {
  const double max_zeta = m.max_zeta.empty() ? 0.5 : Field(m, "max_zeta", m.max_zeta, names, &kNoDimension);
  if (!(max_zeta >= 0.0)) {
    throw core::InputError(m.path + ".max_zeta: expected a damping ratio >= 0, got \"" + m.max_zeta + "\"");
  }
  const core::Dimension hz = FrequencyDimension();
  const double f_min = m.f_min.empty() ? 0.0 : Field(m, "f_min", m.f_min, names, &hz);
  if (!(f_min >= 0.0)) throw core::InputError(m.path + ".f_min: expected a frequency >= 0, got \"" + m.f_min + "\"");
  std::optional<double> at;
  if (!m.at.empty() && m.at != "steady") {
    const core::Dimension time = TimeDimension();
    at = Field(m, "at", m.at, names, &time);
    if (const double t0 = names.Find("t0")->si; *at < t0) {
      throw core::InputError(m.path + ".at: " + Describe(*at) + " s is before t0 = " + Describe(t0) +
                             " s (\"steady\", \"t0\" or a time of the run)");
    }
  }
  const std::string where = at ? "t = " + Describe(*at) + " s" : "the steady state";
  if (!poles_at) {
    note = "no linearisation here (a resonance needs the network: hydromech report, a sweep)";
    return kNaN;
  }
  std::vector<Pole> poles;
  try {
    poles = poles_at(at);
  } catch (const core::SolverError& e) {
    note = "the linearisation at " + where + " failed: " + e.what();
    return kNaN;
  }
  const Pole* found = nullptr;
  for (const Pole& p : poles) {
    if (!(p.p.imag() > 0.0) || !(p.zeta < max_zeta) || !(p.f_n >= f_min)) continue;
    if (found == nullptr || p.f_n < found->f_n) found = &p;
  }
  if (found == nullptr) {
    note = "no complex pole with zeta < " + Describe(max_zeta) + (f_min > 0.0 ? " and f_n >= " + Describe(f_min) + " Hz" : "") +
           " among the " + std::to_string(poles.size()) + " poles at " + where;
    return kNaN;
  }
  return m.value == "zeta" ? found->zeta : found->f_n;
}

/// The reduction of the column over the window (before scale); NaN with a note when undefined.
double Reduce(const MetricSpec& m, const Series& s, const Names& names, const PolesAt& poles_at, std::string& note) {
  if (m.kind == Kind::kResonance) return Resonance(m, names, poles_at, note);
  if (m.kind == Kind::kExpression) {
    const core::Dimension dim = core::ParseUnit(m.unit).dim;
    return Field(m, "value", m.value, names, &dim);
  }
  const std::vector<double>* column = s.Find(m.of);
  if (column == nullptr) {  // CheckMetrics rejects this before a run; a caller that skipped it gets NaN
    note = "no output named " + m.of;
    return kNaN;
  }
  std::vector<double> x = *column;
  if (const double si = s.SiScale(m.of); si != 1.0) {
    for (double& v : x) v *= si;
  }
  for (int k = 0; k < m.derivative; ++k) x = Differentiate(s.t, x);
  if (m.kind != Kind::kCrossing) {
    for (double& v : x) v *= m.scale;  // a deceleration's max is the max of -dv/dt
  }
  if (m.kind == Kind::kFinal) return x.back();
  if (m.kind == Kind::kAt) {
    const core::Dimension time = TimeDimension();
    return Interpolate(s.t, x, Field(m, "at", m.at, names, &time));
  }
  const Bounds b = WindowOf(m, s, names);
  if (!(b.from < b.to)) {
    note = "empty window";
    return kNaN;
  }
  const Window w = Cut(s.t, x, b.from, b.to);
  switch (m.kind) {
    case Kind::kMin: return *std::min_element(w.x.begin(), w.x.end());
    case Kind::kMax: return *std::max_element(w.x.begin(), w.x.end());
    case Kind::kPeak: {
      double p = 0.0;
      for (double v : w.x) p = std::max(p, std::abs(v));
      return p;
    }
    case Kind::kMean: return Integral(w) / (b.to - b.from);
    case Kind::kIntegral: return Integral(w);
    case Kind::kChange: return w.x.back() - w.x.front();
    case Kind::kCrossing: break;
    default: return kNaN;
  }
  const double level = Field(m, "level", m.level, names, nullptr);
  const core::Dimension time = TimeDimension();
  const double since = m.since.empty() ? b.from : Field(m, "since", m.since, names, &time);
  const double t = Crossing(w, level, m.direction);
  if (std::isnan(t)) note = m.of + " does not cross " + m.level + " in the window";
  return t - since;
}

void Judge(const MetricSpec& m, const Names& names, MetricResult& r) {
  const core::Dimension dim = core::ParseUnit(m.unit).dim;
  r.min = m.min.empty() ? kNaN : Field(m, "min", m.min, names, &dim);
  r.max = m.max.empty() ? kNaN : Field(m, "max", m.max, names, &dim);
  if (std::isnan(r.value)) {
    r.status = Status::kUndefined;
    return;
  }
  if (std::isnan(r.min) && std::isnan(r.max)) return;
  r.status = Status::kPass;
  if (r.value < r.min) r.note = "below the minimum";
  if (r.value > r.max) r.note = "above the maximum";
  if (!r.note.empty()) r.status = Status::kFail;
}

double DisplayScale(const std::string& unit) { return core::ParseUnit(unit).scale; }

void CheckSpec(const MetricSpec& m, const std::vector<std::string>& columns) {
  core::Unit unit;
  try {
    unit = core::ParseUnit(m.unit);
  } catch (const core::InputError& e) {
    throw core::InputError(m.path + ".unit: " + e.what());
  }
  if (m.kind == Kind::kCrossing && !(unit.dim == TimeDimension())) {
    throw core::InputError(m.path + ".unit: a crossing is a time, got \"" + m.unit + "\"");
  }
  if (m.kind == Kind::kExpression) {
    if (m.value.empty()) throw core::InputError(m.path + ": missing \"value\" (the expression)");
    return;
  }
  if (m.kind == Kind::kResonance) {
    if (!m.value.empty() && m.value != "f_n" && m.value != "zeta") {
      throw core::InputError(m.path + ".value: a resonance gives \"f_n\" (the default) or \"zeta\", got \"" + m.value + "\"");
    }
    const bool zeta = m.value == "zeta";
    if (!(unit.dim == (zeta ? kNoDimension : FrequencyDimension()))) {
      throw core::InputError(m.path + ".unit: a resonance's " + (zeta ? "damping ratio is dimensionless (\"1\")" : "f_n is a frequency (\"Hz\")") +
                             ", got \"" + m.unit + "\"");
    }
    return;
  }
  if (std::find(columns.begin(), columns.end(), m.of) == columns.end()) {
    std::string list;
    for (const std::string& c : columns) list += (list.empty() ? "" : ", ") + c;
    throw core::InputError(m.path + ".of: no output named \"" + m.of + "\" (outputs: " + list + ")");
  }
  if (m.kind == Kind::kAt && m.at.empty()) throw core::InputError(m.path + ": missing \"at\" (the time)");
  if (m.kind == Kind::kCrossing && m.level.empty()) throw core::InputError(m.path + ": missing \"level\"");
}

}  // namespace

const std::vector<double>* Series::Find(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? nullptr : &columns[static_cast<size_t>(it - names.begin())];
}

double Series::SiScale(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  const size_t k = static_cast<size_t>(it - names.begin());
  if (it == names.end() || k >= units.size() || units[k].empty()) return 1.0;
  try {
    return core::ParseUnit(units[k]).scale;
  } catch (const core::InputError&) {
    return 1.0;  // a unit the reader does not know: taken as SI
  }
}

const char* StatusName(MetricResult::Status s) {
  switch (s) {
    case Status::kPass: return "pass";
    case Status::kFail: return "FAIL";
    case Status::kUndefined: return "undefined";
    default: return "";
  }
}

void CheckMetrics(const std::vector<MetricSpec>& metrics, const std::vector<std::string>& columns,
                  const std::map<std::string, core::Quantity>& parameters, double t0, double t_end) {
  Series s;
  s.t = {t0, 0.5 * (t0 + t_end), t_end};
  s.names = columns;
  s.columns.assign(columns.size(), std::vector<double>(3, 0.0));
  for (const MetricSpec& m : metrics) CheckSpec(m, columns);
  EvaluateMetrics(metrics, s, parameters);  // every expression, its names and dimensions
}

std::vector<double> ResonanceTimes(const std::vector<MetricSpec>& metrics,
                                   const std::map<std::string, core::Quantity>& parameters, double t0, double t_end) {
  const Names names(parameters, t0, t_end);
  const core::Dimension time = TimeDimension();
  std::vector<double> times;
  for (const MetricSpec& m : metrics) {
    if (m.kind != Kind::kResonance || m.at.empty() || m.at == "steady") continue;
    try {
      times.push_back(Field(m, "at", m.at, names, &time));
    } catch (const core::InputError&) {
      // it names an earlier metric (or is bad: CheckMetrics says so): asked for after the run
    }
  }
  return times;
}

std::vector<MetricResult> EvaluateMetrics(const std::vector<MetricSpec>& metrics, const Series& series,
                                          const std::map<std::string, core::Quantity>& parameters,
                                          const PolesAt& poles_at) {
  Names names(parameters, series.t.front(), series.t.back());
  std::vector<MetricResult> out;
  for (const MetricSpec& m : metrics) {
    MetricResult r;
    r.name = m.name;
    r.doc = m.doc;
    r.unit = m.unit;
    r.value = Reduce(m, series, names, poles_at, r.note);
    if (m.kind == Kind::kCrossing || m.kind == Kind::kExpression) r.value *= m.scale;
    r.display = r.value / DisplayScale(m.unit);
    Judge(m, names, r);
    names.Set(m.name, {r.value, core::ParseUnit(m.unit).dim, true});
    out.push_back(r);
  }
  return out;
}

}  // namespace hydromech::solvers
