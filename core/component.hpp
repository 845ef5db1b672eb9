#pragma once
// The contract between a component and the core. A component declares its
// ports, parameters and internal variables, and writes one residual as a
// template on the scalar type. Everything else (index maps, seeding the dual
// numbers, scattering into the sparse matrix) is the core's.
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/ad.hpp"
#include "core/declaration.hpp"
#include "core/errors.hpp"
#include "core/fluid.hpp"

namespace hydromech::core {

bool IsPhysical(Domain d);
const char* DomainName(Domain d);
const char* AcrossName(Domain d);   // "p", "s", "phi", "u"
const char* ThroughName(Domain d);  // "q", "f", "tau", ""
const char* AcrossUnit(Domain d);
const char* ThroughUnit(Domain d);
double AcrossNominal(Domain d);     // magnitude used to scale absolute tolerances

/// The discrete part of an evaluation, owned by the caller (the transient solver):
/// the end of the segment being integrated, a breakpoint whose inputs take their values
/// from the left there (and only there: at the segment's start, where a step's t + h
/// may round to the start itself, they take the new ones), and the modes of all
/// instances held through the current step. Empty modes: free, every switch follows
/// the sign of its guard (steady state, linear analysis, outputs). A NaN mode is free
/// likewise: the solver released it after chattering (a sliding regime).
struct Discrete {
  double left_limit_at = std::numeric_limits<double>::infinity();
  std::vector<double> modes;
  bool LeftLimit(double t) const { return t >= left_limit_at; }
};

/// A table parameter: rows of numbers ([[t, v], ...]).
using Table = std::vector<std::vector<double>>;

/// The bad-input error of one parameter: "<path>.params.<name>: <message>".
inline InputError ParameterError(const std::string& path, const std::string& name, const std::string& message) {
  return InputError(path + ".params." + name + ": " + message);
}

/// The default oil (core/fluid.hpp), one shared object.
const std::shared_ptr<const Fluid>& DefaultFluid();

/// Parameter values of one instance, resolved to SI by the loader.
class Parameters {
 public:
  Parameters(std::string instance, std::string path) : instance_(std::move(instance)), path_(std::move(path)) {}

  bool Given(const std::string& name) const;  // set in the netlist (not a default)

  double Get(const RealParam& d) const { return Real(d.name); }
  int Get(const IntParam& d) const { return Integer(d.name); }
  const std::string& Get(const TextParam& d) const { return Text(d.name); }
  const core::Table& Get(const TableParam& d) const { return TableValue(d.name); }
  /// The value, or `fallback` when the netlist left an optional parameter unset.
  double GetOr(const RealParam& d, double fallback) const { return Given(d.name) ? Real(d.name) : fallback; }
  bool Given(const ParamDecl& d) const { return Given(d.name); }
  [[noreturn]] void Fail(const ParamDecl& d, const std::string& message) const { Fail(d.name, message); }
  const Fluid& fluid() const { return *fluid_; }
  /// The same fluid, shared: a component that evaluates its properties in the residual keeps
  /// this (16 bytes) rather than a copy (136 bytes per volume of a large network).
  const std::shared_ptr<const Fluid>& shared_fluid() const { return fluid_; }
  const std::string& instance() const { return instance_; }
  const std::string& path() const { return path_; }

  /// An InputError naming the parameter: "components.valve.params.x0: <message>".
  [[noreturn]] void Fail(const std::string& name, const std::string& message) const;

  void SetReal(const std::string& name, double v, bool given) { Put(reals_, name, {v, given}); }
  void SetText(const std::string& name, std::string v, bool given) { Put(texts_, name, {std::move(v), given}); }
  void SetTable(const std::string& name, core::Table v, bool given) { Put(tables_, name, {std::move(v), given}); }
  void SetFluid(std::shared_ptr<const Fluid> f) { fluid_ = std::move(f); }

 private:
  // By name: components read through their handles (Get), so a name cannot be misspelt.
  double Real(const std::string& name) const;
  int Integer(const std::string& name) const;  // a Real that must be a whole number
  const std::string& Text(const std::string& name) const;
  const core::Table& TableValue(const std::string& name) const;

  template <typename V>
  struct Entry {
    V value;
    bool given;
  };
  std::string instance_;
  std::string path_;  // JSON path of the instance: "components.valve"
  // A component has a few parameters: a scan of one array beats a tree of nodes (one
  // allocation each, for every instance of a large netlist).
  template <typename V>
  using Entries = std::vector<std::pair<std::string, Entry<V>>>;
  template <typename V>
  static void Put(Entries<V>& entries, const std::string& name, Entry<V> v) {
    for (auto& [n, e] : entries) {
      if (n == name) return void(e = std::move(v));
    }
    entries.emplace_back(name, std::move(v));
  }
  template <typename V>
  static const Entry<V>* FindEntry(const Entries<V>& entries, const std::string& name) {
    for (const auto& [n, e] : entries) {
      if (n == name) return &e;
    }
    return nullptr;
  }
  template <typename V>
  const Entry<V>& Lookup(const Entries<V>& entries, const std::string& name) const;
  Entries<double> reals_;
  Entries<std::string> texts_;
  Entries<core::Table> tables_;
  std::shared_ptr<const Fluid> fluid_ = DefaultFluid();
};

/// What a residual sees: its port values, internal variables and their time derivatives.
template <typename T>
class Locals {
 public:
  Locals(const T* y, const T* yp, int num_ports, double t, bool left_limit, const double* modes = nullptr,
         double* guards = nullptr, bool guards_only = false)
      : y_(y), yp_(yp), num_ports_(num_ports), t_(t), left_limit_(left_limit), modes_(modes), guards_(guards),
        guards_only_(guards_only) {}
  // Named access (the handles of core/declaration.hpp).
  const T& p(HydraulicPort a) const { return y_[a.index]; }
  const T& p_dot(HydraulicPort a) const { return yp_[a.index]; }
  const T& s(TranslationalPort a) const { return y_[a.index]; }
  const T& s_dot(TranslationalPort a) const { return yp_[a.index]; }
  const T& phi(RotationalPort a) const { return y_[a.index]; }
  const T& phi_dot(RotationalPort a) const { return yp_[a.index]; }
  const T& in(SignalIn a) const { return y_[a.index]; }
  const T& in_dot(SignalIn a) const { return yp_[a.index]; }
  /// The value of the component's own signal output (its output equation may read it).
  const T& out(SignalOut a) const { return y_[a.index]; }
  const T& out_dot(SignalOut a) const { return yp_[a.index]; }
  const T& var(VarId v) const { return y_[num_ports_ + v.index]; }
  const T& var_dot(VarId v) const { return yp_[num_ports_ + v.index]; }
  double time() const { return t_; }
  /// True when t sits exactly on a breakpoint that the solver approaches from
  /// the left: inputs then return their value before the discontinuity.
  bool left_limit() const { return left_limit_; }
  /// t is before tb, or at tb approached from the left.
  bool Before(double tb) const { return t_ < tb || (t_ == tb && left_limit_); }

  /// Two-valued mode m (declared in Declaration::modes): on while g > 0. Held through a
  /// step, so the residual stays on one smooth branch; the solver stops where g crosses
  /// zero (+-hysteresis: on -> off at g = -h, off -> on at g = +h) and flips it. Free
  /// (no held modes): the sign of g decides.
  bool Switch(ModeId m, const T& g, double hysteresis = 0.0) const {
    return Switch(m, Value(g) > 0.0, g + hysteresis, hysteresis - g);
  }
  /// Two-valued mode m with its own exit conditions: held on while stay_on > 0, held off
  /// while stay_off > 0 (a contact that closes where the gap closes and opens where its
  /// force would pull). Free: `free_on` decides.
  bool Switch(ModeId m, bool free_on, const T& stay_on, const T& stay_off) const {
    const int k = m.index;
    if (modes_ == nullptr) {
      if (guards_ != nullptr) guards_[k] = free_on ? 1.0 : -1.0;  // for the default InitialModes
      return free_on;
    }
    if (std::isnan(modes_[k])) return free_on;  // released by the solver (sliding): no guard
    const bool on = modes_[k] != 0.0;
    Guard(m, on ? stay_on : stay_off);
    return on;
  }
  /// Mode m as held by the solver, or `free_value` (chosen from the state) when free.
  double Mode(ModeId m, double free_value) const { return mode_free(m) ? free_value : modes_[m.index]; }
  /// Mode m is not held: no held modes at all, or released by the solver after chattering
  /// (NaN; docs/events.md). The component then uses its free (state-decided or regularised) law.
  bool mode_free(ModeId m) const { return modes_ == nullptr || std::isnan(modes_[m.index]); }
  /// The guard of mode m: positive while the held mode is valid (components with
  /// custom modes; Switch records its own).
  void Guard(ModeId m, const T& g) const {
    if (guards_ != nullptr) guards_[m.index] = Value(g);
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

/// u limited to [lo, hi] with the limits as events: modes `upper` and `lower` of the
/// caller's declaration held through a step; an infinite limit has no event.
template <typename T>
T Limit(const Locals<T>& x, const T& u, double lo, double hi, ModeId upper, ModeId lower) {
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
  // Named slots: the through variable into the component at a physical port, the
  // equation of a signal output, the equation of an internal variable.
  T& flow(HydraulicPort a) { return f_[a.index]; }
  T& force(TranslationalPort a) { return f_[a.index]; }
  T& torque(RotationalPort a) { return f_[a.index]; }
  T& output(SignalOut a) { return f_[a.index]; }
  T& internal(VarId v) { return f_[num_ports_ + v.index]; }

 private:
  T* f_;
  int num_ports_;
};

/// Where a component writes its start values (NaN: no opinion): the across value of a
/// port, a signal output, an internal variable, and their time derivatives.
class StartValues {
 public:
  StartValues(double* y, double* yp, int num_ports) : y_(y), yp_(yp), num_ports_(num_ports) {}
  double& p(HydraulicPort a) { return y_[a.index]; }
  double& p_dot(HydraulicPort a) { return yp_[a.index]; }
  double& s(TranslationalPort a) { return y_[a.index]; }
  double& s_dot(TranslationalPort a) { return yp_[a.index]; }
  double& phi(RotationalPort a) { return y_[a.index]; }
  double& phi_dot(RotationalPort a) { return yp_[a.index]; }
  double& out(SignalOut a) { return y_[a.index]; }
  double& var(VarId v) { return y_[num_ports_ + v.index]; }
  double& var_dot(VarId v) { return yp_[num_ports_ + v.index]; }

 private:
  double* y_;
  double* yp_;
  int num_ports_;
};

/// A local slot named by its handle: a port (its across value as a column, its through
/// or output equation as a row) or an internal variable (its value, its equation).
class Slot {
 public:
  template <Domain D>
  Slot(Port<D> p) : index_(p.index), var_(false) {}  // NOLINT: a handle names its slot
  Slot(VarId v) : index_(v.index), var_(true) {}     // NOLINT
  Slot(Var v) : index_(v.index), var_(true) {}       // NOLINT
  int Local(int num_ports) const { return var_ ? num_ports + index_ : index_; }

 private:
  int index_;
  bool var_;
};

/// A component's local Jacobian pattern: which equation slot may depend on which local
/// (value or derivative). Dense unless the component narrows it (ComponentBase::Pattern).
/// Too narrow a pattern cannot drop entries silently: the network evaluates the exact
/// Jacobian at sampled points when it is built and rejects an entry outside the pattern
/// (an InternalError naming the component, the equation and the local).
class Pattern {
 public:
  Pattern(int num_ports, int num_locals)
      : np_(num_ports), n_(num_locals), allowed_(static_cast<size_t>(n_) * n_, 1), weak_(allowed_.size(), 0) {}
  /// Equation `row` depends on the listed locals only.
  void Only(Slot row, std::initializer_list<Slot> cols) {
    const int r = row.Local(np_);
    for (int c = 0; c < n_; ++c) At(r, c) = 0;
    for (Slot c : cols) At(r, c.Local(np_)) = 1;
  }
  /// Equation `row` depends on nothing (a through slot that stays zero).
  void None(Slot row) { Only(row, {}); }
  /// Adds one dependence to a row narrowed by Only (a run-time list).
  void Add(Slot row, Slot col) { At(row.Local(np_), col.Local(np_)) = 1; }
  /// An entry that exists but is too weak to make the DAE solvable (a static
  /// correction's small feedthrough): the network's index-1 check ignores it.
  void Weak(Slot row, Slot col) { weak_[static_cast<size_t>(row.Local(np_)) * n_ + col.Local(np_)] = 1; }

  bool May(int r, int c) const { return allowed_[static_cast<size_t>(r) * n_ + c] != 0; }
  bool IsWeak(int r, int c) const { return weak_[static_cast<size_t>(r) * n_ + c] != 0; }
  int num_locals() const { return n_; }

 private:
  char& At(int r, int c) { return allowed_[static_cast<size_t>(r) * n_ + c]; }
  int np_, n_;
  std::vector<char> allowed_, weak_;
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
  /// The instance's JSON path ("components.valve"), for messages.
  std::string path() const { return path_.empty() ? "components." + name_ : path_; }
  int num_ports() const { return static_cast<int>(decl_->ports.size()); }
  int num_vars() const { return static_cast<int>(vars_.size()); }
  int num_locals() const { return num_ports() + num_vars(); }
  const std::vector<VarDecl>& vars() const { return vars_; }
  bool Connected(int port) const { return (connected_ >> port & 1u) != 0; }
  template <Domain D>
  bool Connected(Port<D> port) const {
    return Connected(port.index);
  }
  void SetConnected(int port, bool c) { connected_ = c ? connected_ | Bit(port) : connected_ & ~Bit(port); }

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
  /// F and kDualWidth directional derivatives. Lane l seeds alpha at y_j for j = col0 + l
  /// and beta at y'_j for j = col0 + l - yp_shift. yp_shift 0: the columns of
  /// alpha dF/dy + beta dF/dy' (IDA's iteration matrix); yp_shift num_locals: dF/dy and
  /// dF/dy' side by side as one row of 2 num_locals columns (LocalJacobians).
  /// `work` holds 2 num_locals jets.
  virtual void EvalJets(double t, bool left, const double* modes, const double* y, const double* yp, double alpha,
                        double beta, int col0, int yp_shift, Jet* work, Jet* f) const = 0;
  /// dF/dy and dF/dy' of the locals at one point, each dense and row-major (nl x nl), in
  /// ceil(2 nl / kDualWidth) evaluations. `work` holds 2 num_locals jets, f num_locals.
  void LocalJacobians(double t, bool left, const double* modes, const double* y, const double* yp, double* dy,
                      double* dyp, Jet* work, Jet* f) const;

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
  void StartInto(double* y, double* yp) const {
    StartValues s(y, yp, num_ports());
    Start(s);
  }
  /// The component's start values, by handle (NaN, the default, is no opinion).
  virtual void Start(StartValues& s) const { (void)s; }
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
  /// Narrows the local Jacobian pattern (core::Pattern, by handles); dense by default.
  virtual void DeclarePattern(Pattern& p) const { (void)p; }
  /// The declared pattern.
  Pattern LocalPattern() const {
    Pattern p(num_ports(), num_locals());
    DeclarePattern(p);
    return p;
  }
  /// After the connections are known: the alternatives of the declaration that name a
  /// signal input (Declaration::alternatives) hold. Throws an InputError naming the path.
  void CheckAlternatives() const;
  /// After the connections are known (the network calls it after CheckAlternatives): a
  /// component whose admissible connections depend on its parameters checks them here and
  /// rejects with FailParameter. Default: nothing to check.
  virtual void CheckConnections() const {}
  /// Whether the component overrides CheckTermination (known at compile time, Component<>):
  /// the network works out the terminations of these components' ports only.
  virtual bool JudgesTerminations() const = 0;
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
  /// An InputError naming the parameter: "components.s.params.signs: <message>".
  [[noreturn]] void FailParameter(const ParamDecl& d, const std::string& message) const {
    throw ParameterError(path(), d.name, message);
  }
  VarId AddVariable(VarDecl v) {
    vars_.push_back(std::move(v));
    return {static_cast<int>(vars_.size()) - 1};
  }

 private:
  // A large netlist holds 1e5 instances or more: per instance, bits instead of containers.
  static constexpr int kMaxFlags = 64;  // ports, parameters of a declaration (checked on construction)
  static std::uint64_t Bit(int k) { return std::uint64_t{1} << k; }

  const Declaration* decl_;
  std::string name_;
  std::vector<VarDecl> vars_;
  std::uint64_t connected_ = 0;         // bit p: port p is connected
  std::uint64_t given_alternatives_ = 0;  // bit k: decl_->params[k], a member of an alternative, was given
  std::string path_;                    // the JSON path, when it is not "components." + name_ (a subcircuit's member)
};

template <typename Derived>
class Component : public ComponentBase {
 public:
  explicit Component(const Parameters& params) : ComponentBase(Derived::kDeclaration, params) {}

  bool JudgesTerminations() const final {
    // Derived's own CheckTermination has Derived in its type; the inherited one, ComponentBase.
    return !std::is_same_v<decltype(&Derived::CheckTermination), decltype(&ComponentBase::CheckTermination)>;
  }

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
                double beta, int col0, int yp_shift, Jet* work, Jet* f) const final {
    const int n = num_locals();
    Jet* jy = work;
    Jet* jyp = work + n;
    for (int i = 0; i < n; ++i) {
      jy[i] = Jet(y[i]);
      jyp[i] = Jet(yp[i]);
      f[i] = Jet(0.0);
      const int k = i - col0;
      if (k >= 0 && k < kDualWidth) jy[i].d[k] = alpha;
      if (k + yp_shift >= 0 && k + yp_shift < kDualWidth) jyp[i].d[k + yp_shift] = beta;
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
                           const GivenValues& given, std::shared_ptr<const Fluid> fluid = DefaultFluid());
/// The same with a fluid of its own (tests, bindings).
Parameters BuildParameters(const Declaration& decl, const std::string& instance, const std::string& path,
                           const GivenValues& given, const Fluid& fluid);

}  // namespace hydromech::core
