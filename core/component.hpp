#pragma once
// The contract between a component and the core. A component declares its
// ports, parameters and internal variables, and writes one residual as a
// template on the scalar type. Everything else (index maps, seeding the dual
// numbers, scattering into the sparse matrix) is the core's.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/ad.hpp"
#include "core/errors.hpp"
#include "core/fluid.hpp"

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

bool IsPhysical(Domain d);
const char* DomainName(Domain d);
const char* AcrossName(Domain d);   // "p", "s", "phi", "u"
const char* ThroughName(Domain d);  // "q", "f", "tau", ""
const char* AcrossUnit(Domain d);
const char* ThroughUnit(Domain d);
double AcrossNominal(Domain d);     // magnitude used to scale absolute tolerances

struct PortDecl {
  std::string name;
  Domain domain;
  std::string doc = "";
  bool optional = false;  // a signal input that may stay unconnected
};

inline constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class ParamKind { kReal, kText, kTable };

struct ParamDecl {
  std::string name;
  std::string unit;  // SI unit of the value; "1" for dimensionless
  std::string doc;
  double default_value = kRequired;  // NaN: required (or optional, see below)
  double lo = -kInf;                 // admissible range, checked at load time
  double hi = kInf;
  ParamKind kind = ParamKind::kReal;
  std::string default_text = "";     // for kText; for kTable a JSON array
  bool optional = false;             // may stay unset without a default (Parameters::Given)
};

/// A real parameter that may stay unset (no default; Parameters::Given says whether
/// the netlist gave it): one of alternative parameterisations, or a start value.
inline ParamDecl OptionalReal(std::string name, std::string unit, std::string doc, double lo = -kInf,
                              double hi = kInf) {
  return {std::move(name), std::move(unit), std::move(doc), kRequired, lo, hi, ParamKind::kReal, "", true};
}

struct VarDecl {
  std::string name;
  std::string unit;
  std::string doc;
  double nominal = 1.0;  // magnitude: absolute tolerance = atol * nominal
};

/// A discrete mode of a component (docs/events.md): the branch of its residual that
/// is held through an integration step (contact open/closed, stick/slip, at a limit).
/// Each mode has one guard, a zero-crossing function that stays positive while the
/// held mode is valid; the solver stops where it falls through zero and asks the
/// component for the new mode (ComponentBase::OnEvent).
struct ModeDecl {
  std::string name;
  std::string doc;
};

struct Declaration {
  std::string type;  // "hydraulic.Volume"
  std::string doc;   // equations, with thesis equation numbers
  std::vector<PortDecl> ports;
  std::vector<ParamDecl> params;
  std::vector<VarDecl> vars;  // internal unknowns, each with one internal equation
  bool uses_fluid = false;
  std::vector<ModeDecl> modes = {};
};

/// The discrete part of an evaluation, owned by the caller (the transient solver):
/// whether t sits on a breakpoint approached from the left, and the modes of all
/// instances held through the current step. Empty modes: free, every switch follows
/// the sign of its guard (steady state, linear analysis, outputs). A NaN mode is free
/// likewise: the solver released it after chattering (a sliding regime).
struct Discrete {
  bool left_limit = false;
  std::vector<double> modes;
};

/// A table parameter: rows of numbers ([[t, v], ...]).
using Table = std::vector<std::vector<double>>;

/// Parameter values of one instance, resolved to SI by the loader.
class Parameters {
 public:
  Parameters(std::string instance, std::string path) : instance_(std::move(instance)), path_(std::move(path)) {}

  double Real(const std::string& name) const;
  int Integer(const std::string& name) const;  // a Real that must be a whole number
  const std::string& Text(const std::string& name) const;
  const core::Table& TableValue(const std::string& name) const;
  bool Given(const std::string& name) const;  // set in the netlist (not a default)
  const Fluid& fluid() const { return fluid_; }
  const std::string& instance() const { return instance_; }

  /// An InputError naming the parameter: "components.valve.params.x0: <message>".
  [[noreturn]] void Fail(const std::string& name, const std::string& message) const;

  void SetReal(const std::string& name, double v, bool given) { reals_[name] = {v, given}; }
  void SetText(const std::string& name, std::string v, bool given) { texts_[name] = {std::move(v), given}; }
  void SetTable(const std::string& name, core::Table v, bool given) { tables_[name] = {std::move(v), given}; }
  void SetFluid(const Fluid& f) { fluid_ = f; }

 private:
  template <typename V>
  struct Entry {
    V value;
    bool given;
  };
  std::string instance_;
  std::string path_;  // JSON path of the instance: "components.valve"
  std::map<std::string, Entry<double>> reals_;
  std::map<std::string, Entry<std::string>> texts_;
  std::map<std::string, Entry<core::Table>> tables_;
  Fluid fluid_;
};

/// What a residual sees: its port values, internal variables and their time derivatives.
template <typename T>
class Locals {
 public:
  Locals(const T* y, const T* yp, int num_ports, double t, bool left_limit, const double* modes = nullptr,
         double* guards = nullptr, bool guards_only = false)
      : y_(y), yp_(yp), num_ports_(num_ports), t_(t), left_limit_(left_limit), modes_(modes), guards_(guards),
        guards_only_(guards_only) {}
  const T& across(int port) const { return y_[port]; }
  const T& across_dot(int port) const { return yp_[port]; }
  const T& in(int port) const { return y_[port]; }  // signal value of a signal port
  const T& var(int k) const { return y_[num_ports_ + k]; }
  const T& var_dot(int k) const { return yp_[num_ports_ + k]; }
  double time() const { return t_; }
  /// True when t sits exactly on a breakpoint that the solver approaches from
  /// the left: inputs then return their value before the discontinuity.
  bool left_limit() const { return left_limit_; }
  /// t is before tb, or at tb approached from the left.
  bool Before(double tb) const { return t_ < tb || (t_ == tb && left_limit_); }

  /// Two-valued mode k (declared in Declaration::modes): on while g > 0. Held through a
  /// step, so the residual stays on one smooth branch; the solver stops where g crosses
  /// zero (+-hysteresis: on -> off at g = -h, off -> on at g = +h) and flips it. Free
  /// (no held modes): the sign of g decides.
  bool Switch(int k, const T& g, double hysteresis = 0.0) const {
    return Switch(k, Value(g) > 0.0, g + hysteresis, hysteresis - g);
  }
  /// Two-valued mode k with its own exit conditions: held on while stay_on > 0, held off
  /// while stay_off > 0 (a contact that closes where the gap closes and opens where its
  /// force would pull). Free: `free_on` decides.
  bool Switch(int k, bool free_on, const T& stay_on, const T& stay_off) const {
    if (modes_ == nullptr) {
      if (guards_ != nullptr) guards_[k] = free_on ? 1.0 : -1.0;  // for the default InitialModes
      return free_on;
    }
    if (std::isnan(modes_[k])) return free_on;  // released by the solver (sliding): no guard
    const bool on = modes_[k] != 0.0;
    Guard(k, on ? stay_on : stay_off);
    return on;
  }
  /// Mode k as held by the solver, or `free_value` (chosen from the state) when free.
  double Mode(int k, double free_value) const { return mode_free(k) ? free_value : modes_[k]; }
  /// Mode k is not held: no held modes at all, or released by the solver after chattering
  /// (NaN; docs/events.md). The component then uses its free (state-decided or regularised) law.
  bool mode_free(int k) const { return modes_ == nullptr || std::isnan(modes_[k]); }
  /// The guard of mode k: positive while the held mode is valid (components with
  /// custom modes; Switch records its own).
  void Guard(int k, const T& g) const {
    if (guards_ != nullptr) guards_[k] = Value(g);
  }
  /// Only the guards are wanted (the solver's check after every step, ComponentBase::
  /// EvalGuards): a component whose equations are costly may return once its last Switch
  /// is done. The generic component test (tests/components/generic_jacobian_test.cpp)
  /// checks every component's guards against its full evaluation.
  bool guards_only() const { return guards_only_; }

 private:
  const T* y_;
  const T* yp_;
  int num_ports_;
  double t_;
  bool left_limit_;
  const double* modes_;
  double* guards_;
  bool guards_only_;
};

/// u limited to [lo, hi] with the limits as events: modes `upper` and `lower` (indices
/// of the caller's declaration) held through a step; an infinite limit has no event.
template <typename T>
T Limit(const Locals<T>& x, const T& u, double lo, double hi, int upper, int lower) {
  if (std::isfinite(hi) && x.Switch(upper, u - hi)) return T(hi);
  if (std::isfinite(lo) && x.Switch(lower, lo - u)) return T(lo);
  return u;
}

/// Where a residual writes: one slot per port (the through variable into the
/// component for a physical port, the output equation for a signal output,
/// unused for a signal input) and one per internal variable.
template <typename T>
class Equations {
 public:
  Equations(T* f, int num_ports) : f_(f), num_ports_(num_ports) {}
  T& through(int port) { return f_[port]; }
  T& output(int port) { return f_[port]; }
  T& internal(int k) { return f_[num_ports_ + k]; }

 private:
  T* f_;
  int num_ports_;
};

/// What the network found at a physical port's node, from the other ports there,
/// at the start values (see ComponentBase::CheckTermination).
struct Termination {
  bool index_problem = false;   // the node is part of a structurally index-2 (or higher) subsystem
  bool blocked = false;         // no other port on the node
  bool across_imposed = false;  // another component fixes the across variable by an equation of its own (a source)
  double conductance = 0.0;     // |sum over the other ports of d through / d across|
  double capacitance = 0.0;     // sum over the other ports of d through / d across'
};

inline constexpr int kDualWidth = 8;
using Jet = Dual<kDualWidth>;

/// Type-erased component as the network sees it. Non-virtual public entry
/// points; the CRTP Component<Derived> supplies the evaluation.
class ComponentBase {
 public:
  explicit ComponentBase(const Declaration& decl, const Parameters& params);
  virtual ~ComponentBase() = default;

  const Declaration& declaration() const { return *decl_; }
  const std::string& name() const { return name_; }
  int num_ports() const { return static_cast<int>(decl_->ports.size()); }
  int num_vars() const { return static_cast<int>(vars_.size()); }
  int num_locals() const { return num_ports() + num_vars(); }
  const std::vector<VarDecl>& vars() const { return vars_; }
  bool Connected(int port) const { return connected_[port]; }
  void SetConnected(int port, bool c) { connected_[port] = c; }

  int num_modes() const { return static_cast<int>(decl_->modes.size()); }
  /// Whether this instance's parameters use its modes at all (a blend instead of the
  /// event, friction of zero): the root function then skips it. Default: any mode declared.
  virtual bool UsesModes() const { return num_modes() > 0; }

  /// F for the locals y, yp (double). `modes`: this instance's held modes (nullptr:
  /// free); `guards`: where the guards are recorded (nullptr: not needed).
  virtual void EvalResidual(double t, bool left, const double* modes, const double* y, const double* yp,
                            double* f, double* guards = nullptr) const = 0;
  /// The guards of the held modes only (Locals::guards_only); f is scratch, not a residual.
  virtual void EvalGuards(double t, bool left, const double* modes, const double* y, const double* yp, double* f,
                          double* guards) const = 0;
  /// F and the directional derivatives alpha dF/dy_j + beta dF/dy'_j for the
  /// local columns j = col0 .. col0+kDualWidth-1. `work` holds 2 num_locals jets.
  virtual void EvalJets(double t, bool left, const double* modes, const double* y, const double* yp, double alpha,
                        double beta, int col0, Jet* work, Jet* f) const = 0;

  /// Modes consistent with a state (at the start, after a re-initialisation).
  /// `free_guards`: the guards of a free evaluation. Default: each Switch on where
  /// its guard is positive.
  virtual void InitialModes(const Locals<double>& x, const double* free_guards, double* modes) const {
    (void)x;
    for (int k = 0; k < num_modes(); ++k) modes[k] = free_guards[k] > 0.0 ? 1.0 : 0.0;
  }
  /// At an event: crossed[k] is true where the guard of mode k fell through zero (the
  /// held mode is no longer valid). Sets the new modes; default: a Switch flips.
  virtual void OnEvent(const Locals<double>& x, const bool* crossed, double* modes) const {
    (void)x;
    for (int k = 0; k < num_modes(); ++k) {
      if (crossed[k]) modes[k] = modes[k] != 0.0 ? 0.0 : 1.0;
    }
  }

  /// Start values for the locals (NaN = no opinion); y' start values likewise.
  virtual void Start(double* y, double* yp) const {
    (void)y;
    (void)yp;
  }
  /// Times in [t0, t1] where an input is discontinuous.
  virtual void Breakpoints(double t0, double t1, std::vector<double>& out) const {
    (void)t0;
    (void)t1;
    (void)out;
  }
  /// Magnitude of a signal output's value (absolute tolerance = atol * nominal);
  /// NaN: the domain's default (1). Sources override it with the size of their values.
  virtual double OutputNominal(int port) const {
    (void)port;
    return std::numeric_limits<double>::quiet_NaN();
  }
  /// Local pattern: true where equation slot r may depend on local r, c. Dense by default.
  virtual bool MayDepend(int r, int c) const {
    (void)r;
    (void)c;
    return true;
  }
  /// Entries that exist but are too weak to make the DAE solvable (a static
  /// correction's small feedthrough): the network's index-1 check ignores them.
  virtual bool WeakDependence(int r, int c) const {
    (void)r;
    (void)c;
    return false;
  }
  /// Judges a physical port's termination (what the network found at its node):
  /// set `error` to reject the netlist (InputError) or `warning` to print one.
  /// Default: any termination is fine.
  virtual void CheckTermination(int port, const Termination& t, std::string& error, std::string& warning) const {
    (void)port;
    (void)t;
    (void)error;
    (void)warning;
  }

 protected:
  /// Internal variables whose number depends on parameters (modal lines).
  void AddVariable(VarDecl v) { vars_.push_back(std::move(v)); }

 private:
  const Declaration* decl_;
  std::string name_;
  std::vector<VarDecl> vars_;
  std::vector<bool> connected_;
};

template <typename Derived>
class Component : public ComponentBase {
 public:
  explicit Component(const Parameters& params) : ComponentBase(Derived::kDeclaration, params) {}

  void EvalResidual(double t, bool left, const double* modes, const double* y, const double* yp, double* f,
                    double* guards = nullptr) const final {
    const int n = num_locals();
    for (int i = 0; i < n; ++i) f[i] = 0.0;
    Locals<double> x(y, yp, num_ports(), t, left, modes, guards);
    Equations<double> eq(f, num_ports());
    static_cast<const Derived*>(this)->Residual(x, eq);
  }

  void EvalGuards(double t, bool left, const double* modes, const double* y, const double* yp, double* f,
                  double* guards) const final {
    Locals<double> x(y, yp, num_ports(), t, left, modes, guards, true);
    Equations<double> eq(f, num_ports());
    static_cast<const Derived*>(this)->Residual(x, eq);
  }

  void EvalJets(double t, bool left, const double* modes, const double* y, const double* yp, double alpha,
                double beta, int col0, Jet* work, Jet* f) const final {
    const int n = num_locals();
    Jet* jy = work;
    Jet* jyp = work + n;
    for (int i = 0; i < n; ++i) {
      jy[i] = Jet(y[i]);
      jyp[i] = Jet(yp[i]);
      f[i] = Jet(0.0);
      const int k = i - col0;
      if (k >= 0 && k < kDualWidth) {
        jy[i].d[k] = alpha;
        jyp[i].d[k] = beta;
      }
    }
    Locals<Jet> x(jy, jyp, num_ports(), t, left, modes);
    Equations<Jet> eq(f, num_ports());
    static_cast<const Derived*>(this)->Residual(x, eq);
  }
};

}  // namespace hydromech::core

namespace hydromech::core {

/// Values of one instance as given (already in SI), before defaults and checks.
struct GivenValues {
  std::map<std::string, double> reals;
  std::map<std::string, std::string> texts;
  std::map<std::string, Table> tables;
};

/// Applies defaults, checks required parameters, bounds and unknown names
/// against the declaration. Errors name "<path>.params.<name>".
Parameters BuildParameters(const Declaration& decl, const std::string& instance, const std::string& path,
                           const GivenValues& given, const Fluid& fluid = Fluid{});

}  // namespace hydromech::core
