#pragma once
// A netlist as one DAE F(t, y, y') = 0. Nodes (connected ports) give one across
// unknown and one conservation equation each (a signal node: the producer's
// output equation); components add their internal unknowns and equations.
// The sparsity pattern is built once; every Jacobian evaluation writes values
// into precomputed CSC positions.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/component.hpp"

namespace hydromech::core {

struct PortRef {
  int instance;
  int port;
};

struct ConnectionSpec {
  std::vector<PortRef> ports;
  std::string path;  // "connections[3]", for messages
};

struct InstanceSpec {
  std::unique_ptr<ComponentBase> component;  // its path() ("components.valve") names it in messages
  double count = 1.0;  // multiplicity: through contributions scale by count
};

/// Instance indices sorted by their components' names, and the search of a name in them (-1
/// if none): the loader resolves connections and the network its probes through it. An entry
/// carries the name's first eight bytes as a number, so that sorting and searching 1e5 names
/// compare inside the index and read a component's name only where those bytes are equal.
class NameIndex {
 public:
  NameIndex() = default;
  explicit NameIndex(const std::vector<InstanceSpec>& instances);
  int Find(const std::vector<InstanceSpec>& instances, std::string_view name) const;
  std::size_t size() const { return entries_.size(); }
  /// The instance indices in the order of their names.
  std::vector<int> Sorted() const;

 private:
  struct Entry {
    std::uint64_t prefix;  // the first 8 bytes, big-endian, zero-padded: ordered as the names
    int index;
  };
  std::vector<Entry> entries_;
};

class Network {
 public:
  using Index = int64_t;  // SUNDIALS' sunindextype and KLU's long variant

  /// Builds and checks the network. Throws InputError for a port connected
  /// twice, mismatched domains, an undriven signal input, a floating node or
  /// a structurally singular system (naming the unmatched variables/equations).
  /// `by_name`: NameIndex(instances) when the caller has made it already (the loader).
  Network(std::vector<InstanceSpec> instances, const std::vector<ConnectionSpec>& connections,
          NameIndex by_name = {});

  int size() const { return static_cast<int>(var_names_.size()); }
  const std::vector<std::string>& variable_names() const { return var_names_; }
  /// "sum of q at node (r.b, v.a)", "valve: equation of x" (for messages; made when asked).
  std::string equation_name(int row) const;
  /// Components a variable belongs to (one for an internal variable, all on a node).
  std::string variable_owners(int j) const;
  const std::vector<double>& nominal() const { return nominal_; }
  /// 1 where y' appears in some equation (differential), 0 for algebraic.
  const std::vector<double>& differential() const { return differential_; }

  /// F(t, y, y'); `d`: the held modes and the left limit (nullptr: free modes, t not a left limit).
  /// `only`: the contributions of these instances alone (rows no listed instance feeds are 0).
  void Residual(double t, const double* y, const double* yp, double* f, const Discrete* d = nullptr,
                const std::vector<int>* only = nullptr) const;
  /// values[k] = alpha dF/dy + beta dF/dy' at the pattern's k-th entry.
  void Jacobian(double t, const double* y, const double* yp, double alpha, double beta, double* values,
                const Discrete* d = nullptr) const;

  // Events (docs/events.md). Modes of all instances in one vector, instance by instance.
  int num_modes() const { return num_modes_; }
  /// "lining.contact" for the global mode k.
  std::string mode_name(int k) const;
  /// Component instance of the global mode k.
  int mode_instance(int k) const { return mode_owner_[k]; }
  /// Modes consistent with the state (components' InitialModes on a free evaluation).
  std::vector<double> InitialModes(double t, const double* y, const double* yp, bool left_limit = false) const;
  /// The guards of the held modes d.modes: g[k] > 0 while mode k is valid.
  void Guards(double t, const double* y, const double* yp, const Discrete& d, double* g) const;
  /// New modes where crossed[k] (a guard fell through zero); returns the global modes that changed.
  std::vector<int> ApplyEvent(double t, const double* y, const double* yp, const bool* crossed, Discrete& d) const;
  const std::vector<Index>& col_ptr() const { return col_ptr_; }
  const std::vector<Index>& row_index() const { return row_index_; }
  Index nnz() const { return static_cast<Index>(row_index_.size()); }

  /// Start values from the components; unset entries 0.
  void Start(double* y, double* yp) const;
  /// Sorted, unique input discontinuities in [t0, t1].
  std::vector<double> Breakpoints(double t0, double t1) const;

  struct Probe {
    enum Kind { kVariable, kDerivative, kThrough } kind;
    int index;  // variable, or instance for kThrough
    int port;
  };
  /// "inst.port", "inst.port.p" (across), "inst.port.q" (through x count), "inst.var";
  /// `derivative`: the time derivative of the across value or variable (an output's
  /// "der(...)" syntax is the netlist's: netlists::FindOutputProbe). Throws InputError
  /// naming the unknown part.
  Probe FindProbe(const std::string& name, bool derivative = false) const;
  double Evaluate(const Probe& probe, double t, const double* y, const double* yp,
                  const Discrete* d = nullptr) const;
  /// What instance i's local equation `local` adds to its row in Residual: for an internal
  /// equation, a row of its own, the whole row at the cost of one instance; for a physical
  /// port, its through value times the multiplicity.
  double LocalResidual(int instance, int local, double t, const double* y, const double* yp,
                       const Discrete* d = nullptr) const;
  /// The SI unit of a probe's value: "Pa", "m^3/s", "m/s" for the derivative of a position;
  /// "" for a signal (a signal's unit is what the netlist makes of it).
  std::string ProbeUnit(const Probe& probe) const;
  /// One name FindProbe accepts, with its SI unit ("" for a signal) and what it is.
  struct ProbeEntry {
    std::string name, unit, kind, doc;  // kind: "across", "through", "signal", "internal", "derivative"
  };
  /// Every probe name, instance by instance: each connected port's across value (or signal),
  /// each physical port's through value, each internal variable, and "der(NAME)" of every
  /// variable whose derivative enters the DAE.
  std::vector<ProbeEntry> ListProbes() const;

  /// Sampled structure (see ProbeStructure): whether a row depends on any y'.
  const std::vector<char>& row_has_derivative() const { return row_has_derivative_; }

  int num_instances() const { return static_cast<int>(instances_.size()); }
  /// The unknowns of the signal nodes; each one's row is its producer's output equation.
  const std::vector<int>& signal_nodes() const { return signal_nodes_; }
  /// The components' termination warnings (line ends whose form does not suit their
  /// termination, docs/transmission-lines.md) at the state y, y' = 0: the operating point, once known.
  std::vector<std::string> TerminationWarnings(const double* y) const;
  /// For the equation of a node: the start-value parameters (p0, s0, phi0) of the
  /// components on it, as "components.V0.params.p0" (advice when a steady state fails).
  std::vector<std::string> StartValueParameters(int row) const;
  const ComponentBase& component(int i) const { return *instances_[i].component; }
  double count(int i) const { return instances_[i].count; }
  int FindInstance(const std::string& name) const;  // -1 if none
  /// Global variable index of a local slot of an instance (-1: unconnected input).
  int LocalVariable(int instance, int local) const { return var_store_[maps_[instance].slot + local]; }
  /// The global row a local equation adds into (-1: none).
  int LocalRow(int instance, int local) const { return row_store_[maps_[instance].slot + local]; }

 private:
  /// A run of one of the network's flat arrays (the instances' slots side by side: one
  /// sweep of memory per residual, no allocation per instance).
  template <typename T>
  struct Slice {
    T* data = nullptr;
    int count = 0;
    size_t size() const { return static_cast<size_t>(count); }
    T& operator[](size_t k) const { return data[k]; }
    T* begin() const { return data; }
    T* end() const { return data + count; }
  };
  /// Where an instance's slots are in the flat arrays.
  struct LocalMap {
    int slot = 0;        // first of its nl locals in var_store_, row_store_, weight_store_
    int nl = 0;
    size_t pos = 0;      // first of its nl x nl entries in pos_store_
    int weak = 0, num_weak = 0;  // its run of weak_store_
  };
  /// An instance's slots (kConst: read only).
  template <bool kConst>
  struct LocalSlots {
    template <typename T>
    using S = Slice<std::conditional_t<kConst, const T, T>>;
    S<int> var;        // local slot -> global variable (-1: none)
    S<int> row;        // local equation slot -> global row (-1: none)
    S<double> weight;  // count for physical through slots
    S<Index> pos;      // row-major local (r, c) -> CSC value index (or one of the codes below)
    S<int> weak;       // row-major codes r nl + c of the weak entries (Pattern::Weak)
  };
  LocalSlots<true> View(int i) const { return Slots<true>(*this, i); }
  LocalSlots<false> Edit(int i) { return Slots<false>(*this, i); }
  template <bool kConst, typename Net>
  static LocalSlots<kConst> Slots(Net& net, int i) {
    const LocalMap& m = net.maps_[i];
    return {{net.var_store_.data() + m.slot, m.nl},
            {net.row_store_.data() + m.slot, m.nl},
            {net.weight_store_.data() + m.slot, m.nl},
            {net.pos_store_.data() + m.pos, m.nl * m.nl},
            {net.weak_store_.data() + m.weak, m.num_weak}};
  }
  std::vector<int> var_store_, row_store_, weak_store_;
  std::vector<double> weight_store_;
  std::vector<Index> pos_store_;
  static constexpr Index kNoEntry = -1;         // no global row or column, or a zero weight
  static constexpr Index kOutsidePattern = -2;  // the component declares no dependence
  static constexpr Index kInPattern = -3;       // (while building) in the pattern, position not yet known
  bool Weak(int i, int r, int k) const;
  void SampleJacobians(const double* y, const double* yp, double* vy, double* vyp) const;
  void Gather(int i, const double* y, const double* yp) const;
  void AddResidual(int i, double t, bool left, const double* y, const double* yp, double* f, const Discrete* d) const;
  // The component objects lie apart on the heap, and loading one is most of an instance's
  // cost in a large network's residual: fetch the object's first lines a few instances ahead.
  static constexpr int kPrefetchAhead = 4;
  void Prefetch(int i) const {
    if (i >= num_instances()) return;
    const char* object = reinterpret_cast<const char*>(instances_[i].component.get());
    for (int line = 0; line < 4; ++line) __builtin_prefetch(object + 64 * line);
  }
  const double* ModesOf(int i, const Discrete* d) const {
    return d != nullptr && !d->modes.empty() ? d->modes.data() + mode_offset_[i] : nullptr;
  }
  void BuildNodes(const std::vector<ConnectionSpec>& connections);
  void ConnectPorts(const std::vector<ConnectionSpec>& connections, std::vector<std::vector<PortRef>>& node_ports);
  void NameNodes();
  void MapLocals();
  void BuildPattern();
  void ProbeStructure();
  void CheckIndexAndTerminations(const std::vector<char>& nz_y, const std::vector<char>& nz_yp);
  void MarkSuspectNodes(const std::vector<char>& singular);
  /// ap, ai: the sampled pattern in CSC (btf takes them non-const; ai gets one entry when empty).
  void CheckStructuralRank(std::vector<Index>& ap, std::vector<Index>& ai) const;
  void CheckTerminations();
  std::string NodePortNames(int node) const;  // "r.b, v.a"
  std::string IndexTwoAdvice(const std::vector<char>& suspect, const std::vector<char>& driven) const;
  struct TerminationBlocks {
    std::vector<size_t> at;               // instance -> its offset (np nl values) in each array
    std::vector<double> jy, jyp, jcol;    // dF_port/dy, dF_port/dy', dF/dy_port
  };
  TerminationBlocks BlocksOf(const double* y, const std::vector<char>& needed) const;
  Termination TerminationAt(const PortRef& port, const TerminationBlocks& b, std::vector<char>* driven) const;
  void ForEachTermination(const double* y, std::vector<char>* driven,
                          const std::function<void(int, int, const Termination&)>& visit) const;

  std::vector<InstanceSpec> instances_;
  std::vector<LocalMap> maps_;
  std::vector<std::string> var_names_;
  std::vector<const char*> var_units_;  // static (AcrossUnit) or the owning component's VarDecl
  std::vector<int> var_instance_;          // internal variable j -> its instance (j - num_nodes_)
  NameIndex by_name_;                      // instance indices sorted by name (FindInstance)
  std::vector<double> nominal_, differential_;
  std::vector<char> signal_nominal_given_;  // per node
  std::vector<int> signal_nodes_;
  std::vector<char> row_has_derivative_;
  std::vector<Index> col_ptr_, row_index_;
  std::vector<PortRef> node_port_store_;          // the ports of node k: [node_port_begin_[k], ...[k + 1])
  std::vector<int> node_port_begin_;
  Slice<const PortRef> PortsOf(int node) const {
    return {node_port_store_.data() + node_port_begin_[node], node_port_begin_[node + 1] - node_port_begin_[node]};
  }
  std::vector<int> port_node_, port_begin_;       // while building: port p of instance i -> node
  int& PortNode(int i, int p) { return port_node_[port_begin_[i] + p]; }
  int num_nodes_ = 0;
  int max_locals_ = 0;
  // Scratch for the hot path, sized once.
  mutable std::vector<double> ly_, lyp_, lf_;
  mutable std::vector<Jet> jwork_, jf_;
  mutable std::vector<double> lg_;       // guards of one instance
  std::vector<int> mode_offset_;         // instance -> its first global mode
  std::vector<int> mode_owner_;          // global mode -> instance
  std::vector<int> guarded_;             // instances whose guards the root function evaluates
  std::vector<char> suspect_;            // per node: part of a structurally index-2 subsystem
  int num_modes_ = 0;
};

}  // namespace hydromech::core
