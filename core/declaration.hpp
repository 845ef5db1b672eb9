#pragma once
// What a component declares: its ports, parameters, internal variables and modes,
// each once, as a named handle that the residual, the start values, the pattern and
// the generated docs all use (docs/writing-components.md). The core checks what a
// declaration says (bounds, whole numbers, allowed texts, alternative parameter
// sets) so that a component's constructor only reads values.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace hydromech::core {

/// A port's domain. Physical ports carry an across variable (a node unknown)
/// and a through variable (summed to zero at the node); signal ports a real value.
enum class Domain {
  kHydraulic,      // pressure p [Pa] / volume flow q [m^3/s], positive into the component
  kTranslational,  // position s [m] / force f [N], positive into the component (Modelica flange)
  kRotational,     // angle phi [rad] / torque tau [N m]
  kSignalIn,       // causal input, reads the value of the connected output
  kSignalOut       // causal output, the component supplies its equation
};

inline constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Ports --------------------------------------------------------------------------

/// A named port handle: `static constexpr core::HydraulicPort kA{0, "a", "inlet"};`.
/// The index is the port's place in Declaration::ports (checked at registration).
template <Domain D>
struct Port {
  int index;
  const char* name = "";
  const char* doc = "";
  bool optional = false;  // a signal input that may stay unconnected
  /// A signal input that may stay unconnected (the component falls back to a parameter).
  constexpr Port Optional() const { return {index, name, doc, true}; }
};
using HydraulicPort = Port<Domain::kHydraulic>;
using TranslationalPort = Port<Domain::kTranslational>;
using RotationalPort = Port<Domain::kRotational>;
using SignalIn = Port<Domain::kSignalIn>;
using SignalOut = Port<Domain::kSignalOut>;

struct PortDecl {
  PortDecl(std::string n, Domain d, std::string doc_text = "", bool opt = false)
      : name(std::move(n)), domain(d), doc(std::move(doc_text)), optional(opt) {}
  template <Domain D>
  PortDecl(const Port<D>& p)  // NOLINT: a handle is its declaration
      : name(p.name), domain(D), doc(p.doc), optional(p.optional), index(p.index) {}
  std::string name;
  Domain domain;
  std::string doc;
  bool optional = false;
  int index = -1;  // the handle's index (-1: declared without one)
};

// ---- Internal variables and modes ---------------------------------------------------

/// An internal unknown as the residual addresses it (its own equation slot and value).
struct VarId {
  int index;
};

/// A named internal variable: `static constexpr core::Var kX{0, "x", "m", "spool position", 1e-3};`
/// (the last field is the nominal magnitude: absolute tolerance = atol * nominal).
struct Var {
  int index;
  const char* name;
  const char* unit;
  const char* doc;
  double nominal = 1.0;
  constexpr operator VarId() const { return {index}; }  // NOLINT: a handle addresses its variable
};

struct VarDecl {
  VarDecl(std::string n, std::string u, std::string d, double nom = 1.0)
      : name(std::move(n)), unit(std::move(u)), doc(std::move(d)), nominal(nom) {}
  VarDecl(const Var& v)  // NOLINT
      : name(v.name), unit(v.unit), doc(v.doc), nominal(v.nominal), index(v.index) {}
  std::string name;
  std::string unit;
  std::string doc;
  double nominal = 1.0;
  int index = -1;
};

/// A discrete mode of a component (docs/events.md): the branch of its residual that
/// is held through an integration step (contact open/closed, stick/slip, at a limit).
/// Each mode has one guard, a zero-crossing function that stays positive while the
/// held mode is valid; the solver stops where it falls through zero and asks the
/// component for the new mode (ComponentBase::OnEvent).
/// `static constexpr core::ModeId kContact{0, "contact", "the lining touches the disc"};`
struct ModeId {
  int index;
  const char* name = "";
  const char* doc = "";
};

struct ModeDecl {
  ModeDecl(std::string n, std::string d) : name(std::move(n)), doc(std::move(d)) {}
  ModeDecl(const ModeId& m) : name(m.name), doc(m.doc), index(m.index) {}  // NOLINT
  std::string name;
  std::string doc;
  int index = -1;
};

// ---- Parameters ---------------------------------------------------------------------

enum class ParamKind { kReal, kInteger, kText, kTable };

/// One parameter: name, SI unit, doc, default (or required/optional), admissible range
/// with open or closed ends, allowed texts. Written with the builders below, one line each:
///   core::Real("V", "m^3", "fluid volume").Positive()
///   core::Real("Cd", "1", "discharge coefficient").Default(0.611).Above(0).AtMost(1)
///   core::Integer("Nd", "discs in series").Default(1).AtLeast(1).AtMost(10000)
///   core::Text("model", "friction law").Default("stick-slip").OneOf({"stick-slip", "tanh"})
struct ParamDecl {
  std::string name;
  std::string unit;  // SI unit of the value; "1" for dimensionless
  std::string doc;
  double default_value = kRequired;  // NaN: required, unless optional
  double lo = -kInf, hi = kInf;      // admissible range, checked at load time
  ParamKind kind = ParamKind::kReal;
  std::string default_text = "";     // for kText; for kTable a JSON array
  bool optional = false;             // may stay unset without a default (Parameters::Given)
  bool lo_open = false, hi_open = false;
  std::vector<std::string> allowed = {};  // kText: the admissible values (empty: any)

  bool required() const;
  /// v lies in the admissible range (open or closed ends).
  bool Admits(double v) const;
  /// "(0, inf)", "[0, 1]"; empty when unbounded.
  std::string RangeText() const;
};

/// A typed parameter handle: what Parameters::Get returns follows its kind.
template <ParamKind K>
struct TypedParam : ParamDecl {
  TypedParam Default(double v) const { return With([&](TypedParam& p) { p.default_value = v; }); }
  TypedParam Default(std::string v) const { return With([&](TypedParam& p) { p.default_text = std::move(v); }); }
  /// May stay unset (no default): one of alternative parameterisations, or a start value.
  TypedParam Optional() const { return With([](TypedParam& p) { p.optional = true; }); }
  TypedParam Above(double v) const { return With([&](TypedParam& p) { p.lo = v, p.lo_open = true; }); }
  TypedParam AtLeast(double v) const { return With([&](TypedParam& p) { p.lo = v, p.lo_open = false; }); }
  TypedParam Below(double v) const { return With([&](TypedParam& p) { p.hi = v, p.hi_open = true; }); }
  TypedParam AtMost(double v) const { return With([&](TypedParam& p) { p.hi = v, p.hi_open = false; }); }
  TypedParam Positive() const { return Above(0.0); }
  TypedParam NonNegative() const { return AtLeast(0.0); }
  TypedParam OneOf(std::vector<std::string> values) const {
    return With([&](TypedParam& p) { p.allowed = std::move(values); });
  }

 private:
  template <typename F>
  TypedParam With(F f) const {
    TypedParam p = *this;
    f(p);
    return p;
  }
};
using RealParam = TypedParam<ParamKind::kReal>;
using IntParam = TypedParam<ParamKind::kInteger>;
using TextParam = TypedParam<ParamKind::kText>;
using TableParam = TypedParam<ParamKind::kTable>;

inline RealParam Real(std::string name, std::string unit, std::string doc) {
  RealParam p;
  p.name = std::move(name), p.unit = std::move(unit), p.doc = std::move(doc), p.kind = ParamKind::kReal;
  return p;
}
inline IntParam Integer(std::string name, std::string doc) {
  IntParam p;
  p.name = std::move(name), p.unit = "1", p.doc = std::move(doc), p.kind = ParamKind::kInteger;
  return p;
}
inline TextParam Text(std::string name, std::string doc) {
  TextParam p;
  p.name = std::move(name), p.unit = "", p.doc = std::move(doc), p.kind = ParamKind::kText;
  return p;
}
/// Rows of numbers ([[t, v], ...]); `unit` names the columns' units for the docs.
inline TableParam Rows(std::string name, std::string unit, std::string doc) {
  TableParam p;
  p.name = std::move(name), p.unit = std::move(unit), p.doc = std::move(doc), p.kind = ParamKind::kTable;
  return p;
}

/// Alternative parameterisations, of which the netlist gives one: each alternative is
/// a set of parameters given together, or an optional signal input that is connected.
///   core::OneOf({{"A"}, {"d"}, {"area"}})                        // exactly one
///   core::OneOf({{"w"}, {"Q_rated", "I_rated", "I_lin"}})         // w, or all three
///   core::OneOf({{"deflection"}, {"force"}}).Optional()           // at most one
/// The core rejects two alternatives, an incomplete one, or none (unless optional),
/// naming the JSON path; a group with a signal input is checked once the network knows
/// the connections.
struct Alternatives {
  std::vector<std::vector<std::string>> sets;
  bool required = true;
  Alternatives Optional() const {
    Alternatives a = *this;
    a.required = false;
    return a;
  }
};
inline Alternatives OneOf(std::vector<std::vector<std::string>> sets) { return {std::move(sets), true}; }

struct Declaration {
  std::string type;  // "hydraulic.Volume"
  std::string doc;   // a one-line summary; the physics is in the class comment
  std::vector<PortDecl> ports;
  std::vector<ParamDecl> params;
  std::vector<VarDecl> vars = {};  // internal unknowns, each with one internal equation
  bool uses_fluid = false;
  std::vector<ModeDecl> modes = {};
  std::vector<Alternatives> alternatives = {};
};

/// Developer errors in a declaration (a handle's index out of place, an alternative that
/// names nothing declared): an InternalError at registration, so every test sees it.
void CheckDeclaration(const Declaration& decl);

}  // namespace hydromech::core
