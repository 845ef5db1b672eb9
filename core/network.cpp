#include "core/network.hpp"

#include "core/suggest.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <string_view>

extern "C" {
#include <btf.h>
}

#include <cstdio>

namespace hydromech::core {

namespace {
std::string PortName(const ComponentBase& c, int port) {
  return c.name() + "." + c.declaration().ports[port].name;
}

std::string LocalName(const ComponentBase& c, int k) {
  return k < c.num_ports() ? "port " + c.declaration().ports[k].name : "variable " + c.vars()[k - c.num_ports()].name;
}

// The structurally singular part of a matching (Dulmage-Mendelsohn): everything reachable
// by alternating paths from an unmatched equation or an unmatched variable. Per index
// (rows and columns share them): 1 when the row or the column is in that part.
std::vector<char> SingularPart(int n, const std::vector<Network::Index>& ap, const std::vector<Network::Index>& ai,
                               const std::vector<Network::Index>& match) {
  std::vector<Network::Index> row_match_col(n, -1), col_match_row(n, -1);
  for (int r = 0; r < n; ++r) {
    if (match[r] >= 0 && match[r] < n) {
      row_match_col[r] = match[r];
      col_match_row[match[r]] = r;
    }
  }
  std::vector<std::vector<int>> row_cols(n);
  for (int j = 0; j < n; ++j) {
    for (Network::Index k = ap[j]; k < ap[j + 1]; ++k) row_cols[ai[k]].push_back(j);
  }
  std::vector<char> row_seen(n, 0), col_seen(n, 0);
  std::vector<int> stack;
  for (int r = 0; r < n; ++r) {  // over-determined part: row -> its columns -> their matched rows
    if (row_match_col[r] >= 0 || row_seen[r]) continue;
    stack.assign(1, r);
    row_seen[r] = 1;
    while (!stack.empty()) {
      const int rr = stack.back();
      stack.pop_back();
      for (int j : row_cols[rr]) {
        col_seen[j] = 1;
        const Network::Index r2 = col_match_row[j];
        if (r2 >= 0 && !row_seen[r2]) {
          row_seen[r2] = 1;
          stack.push_back(static_cast<int>(r2));
        }
      }
    }
  }
  for (int j = 0; j < n; ++j) {  // under-determined part: column -> its rows -> their matched columns
    if (col_match_row[j] >= 0 || col_seen[j] == 2) continue;
    stack.assign(1, j);
    col_seen[j] = 2;
    while (!stack.empty()) {
      const int jj = stack.back();
      stack.pop_back();
      for (Network::Index k = ap[jj]; k < ap[jj + 1]; ++k) {
        const Network::Index r = ai[k];
        row_seen[r] = 1;
        const Network::Index j2 = row_match_col[r];
        if (j2 >= 0 && col_seen[j2] != 2) {
          col_seen[j2] = 2;
          stack.push_back(static_cast<int>(j2));
        }
      }
    }
  }
  std::vector<char> out(n, 0);
  for (int j = 0; j < n; ++j) out[j] = row_seen[j] || col_seen[j];
  return out;
}

}  // namespace

Network::Network(std::vector<InstanceSpec> instances, const std::vector<ConnectionSpec>& connections,
                 NameIndex by_name)
    : instances_(std::move(instances)), by_name_(std::move(by_name)) {
  for (int i = 0; i < num_instances(); ++i) {
    mode_offset_.push_back(num_modes_);
    for (int k = 0; k < instances_[i].component->num_modes(); ++k) mode_owner_.push_back(i);
    num_modes_ += instances_[i].component->num_modes();
  }
  if (by_name_.size() != instances_.size()) by_name_ = NameIndex(instances_);
  BuildNodes(connections);
  for (int i = 0; i < num_instances(); ++i) {
    if (instances_[i].component->UsesModes()) guarded_.push_back(i);  // after the connections are known
  }
  BuildPattern();
  ProbeStructure();
}

void Network::BuildNodes(const std::vector<ConnectionSpec>& connections) {
  std::vector<std::vector<PortRef>> node_ports;
  ConnectPorts(connections, node_ports);
  num_nodes_ = static_cast<int>(node_ports.size());
  node_port_begin_.assign(num_nodes_ + 1, 0);
  for (int node = 0; node < num_nodes_; ++node) {
    node_port_begin_[node + 1] = node_port_begin_[node] + static_cast<int>(node_ports[node].size());
  }
  node_port_store_.reserve(node_port_begin_.back());
  for (const auto& ports : node_ports) node_port_store_.insert(node_port_store_.end(), ports.begin(), ports.end());
  NameNodes();
  MapLocals();
  port_node_ = {};  // in maps_ from here on
  port_begin_ = {};
}

// One node per connection; ports left unconnected get a node of their own (a blocked
// hydraulic port, a free flange, an unused signal output).
void Network::ConnectPorts(const std::vector<ConnectionSpec>& connections,
                           std::vector<std::vector<PortRef>>& node_ports) {
  const int n_inst = num_instances();
  port_begin_.assign(n_inst + 1, 0);
  for (int i = 0; i < n_inst; ++i) port_begin_[i + 1] = port_begin_[i] + instances_[i].component->num_ports();
  port_node_.assign(port_begin_.back(), -1);
  node_ports.reserve(connections.size());
  // Where a port was connected: its node is the connection of that index, at its position there.
  const auto connected_at = [&](const PortRef& ref) {
    const int node = PortNode(ref.instance, ref.port);
    const auto& ports = node_ports[node];
    const auto k = std::find_if(ports.begin(), ports.end(),
                                [&](const PortRef& q) { return q.instance == ref.instance && q.port == ref.port; });
    return connections[node].path + "[" + std::to_string(k - ports.begin()) + "]";
  };
  for (const ConnectionSpec& conn : connections) {
    const int node = static_cast<int>(node_ports.size());
    node_ports.emplace_back();
    node_ports.back().reserve(conn.ports.size());
    Domain domain{};
    for (size_t k = 0; k < conn.ports.size(); ++k) {
      const PortRef& ref = conn.ports[k];
      ComponentBase& c = *instances_[ref.instance].component;
      const Domain d = c.declaration().ports[ref.port].domain;
      const auto where = [&] { return conn.path + "[" + std::to_string(k) + "]"; };
      if (PortNode(ref.instance, ref.port) >= 0) {
        throw InputError(where() + ": port " + PortName(c, ref.port) + " is already connected at " +
                         connected_at(ref) + "; list all ports of one node in a single connection");
      }
      const auto signalish = [](Domain x) { return !IsPhysical(x); };
      if (k == 0) {
        domain = d;
      } else if (signalish(d) != signalish(domain) || (IsPhysical(d) && d != domain)) {
        const PortRef& first = conn.ports[0];
        throw InputError(where() + ": cannot connect " + PortName(c, ref.port) + " (" + DomainName(d) + ") to " +
                         PortName(*instances_[first.instance].component, first.port) + " (" +
                         DomainName(domain) + ")");
      }
      PortNode(ref.instance, ref.port) = node;
      c.SetConnected(ref.port, true);
      node_ports[node].push_back(ref);
    }
  }
  for (int i = 0; i < n_inst; ++i) {
    ComponentBase& c = *instances_[i].component;
    for (int p = 0; p < c.num_ports(); ++p) {
      if (PortNode(i, p) >= 0) continue;
      const PortDecl& decl = c.declaration().ports[p];
      if (decl.domain == Domain::kSignalIn) {
        if (decl.optional) continue;  // the component falls back to its parameter
        throw InputError(instances_[i].component->path() + ": signal input '" + decl.name +
                         "' is not connected (connect it to a signal output)");
      }
      PortNode(i, p) = static_cast<int>(node_ports.size());
      node_ports.push_back({PortRef{i, p}});
    }
    c.CheckAlternatives();  // an alternative that is a signal input: now known
    c.CheckConnections();
  }
}

// The node unknowns, their names, nominal values and rows. A signal node needs exactly
// one producer.
void Network::NameNodes() {
  size_t unknowns = num_nodes_;  // and the internal variables MapLocals appends
  for (const InstanceSpec& inst : instances_) unknowns += inst.component->num_vars();
  nominal_.reserve(unknowns);
  var_names_.reserve(unknowns);
  var_units_.reserve(unknowns);
  signal_nominal_given_.reserve(num_nodes_);
  std::vector<int> signal_producer(num_nodes_, -1);
  for (int node = 0; node < num_nodes_; ++node) {
    const PortRef& first = PortsOf(node)[0];
    const ComponentBase& c0 = *instances_[first.instance].component;
    const Domain d = c0.declaration().ports[first.port].domain;
    for (const PortRef& r : PortsOf(node)) {
      if (instances_[r.instance].component->declaration().ports[r.port].domain == Domain::kSignalOut) {
        if (signal_producer[node] >= 0) {
          throw InputError("connections: signal node (" + NodePortNames(node) + ") has more than one output driving it");
        }
        signal_producer[node] = static_cast<int>(&r - PortsOf(node).data);
      }
    }
    if (!IsPhysical(d) && signal_producer[node] < 0) {
      throw InputError("connections: signal node (" + NodePortNames(node) + ") has no output driving it");
    }
    const PortRef& named = IsPhysical(d) ? first : PortsOf(node)[signal_producer[node]];
    const ComponentBase& cn = *instances_[named.instance].component;
    const Domain dn = cn.declaration().ports[named.port].domain;
    var_names_.push_back(PortName(cn, named.port) + (IsPhysical(dn) ? std::string(".") + AcrossName(dn) : ""));
    var_units_.push_back(IsPhysical(dn) ? AcrossUnit(dn) : "");
    const double out_nominal = IsPhysical(dn) ? std::nan("") : cn.OutputNominal(named.port);
    const bool given = std::isfinite(out_nominal) && out_nominal > 0.0;
    nominal_.push_back(given ? out_nominal : AcrossNominal(dn));
    signal_nominal_given_.push_back(given);
    if (!IsPhysical(dn)) signal_nodes_.push_back(node);
  }

}

// Each instance's locals to global unknowns and rows; its internal variables appended.
void Network::MapLocals() {
  const int n_inst = num_instances();
  maps_.resize(n_inst);
  size_t slots = 0;
  for (int i = 0; i < n_inst; ++i) slots += instances_[i].component->num_locals();
  var_store_.resize(slots);
  row_store_.resize(slots);
  weight_store_.resize(slots);
  size_t at = 0;
  for (int i = 0; i < n_inst; ++i) {
    ComponentBase& c = *instances_[i].component;
    const int np = c.num_ports(), nl = c.num_locals();
    maps_[i].slot = static_cast<int>(at);
    maps_[i].nl = nl;
    at += nl;
    const auto m = Edit(i);
    for (int p = 0; p < np; ++p) {
      const int node = PortNode(i, p);
      const Domain d = c.declaration().ports[p].domain;
      m.var[p] = node;
      m.row[p] = IsPhysical(d) || d == Domain::kSignalOut ? node : -1;
      m.weight[p] = IsPhysical(d) ? instances_[i].count : d == Domain::kSignalOut ? 1.0 : 0.0;
    }
    for (int k = np; k < nl; ++k) {
      const VarDecl& v = c.vars()[k - np];
      const int j = static_cast<int>(var_names_.size());
      m.var[k] = m.row[k] = j;
      m.weight[k] = 1.0;
      var_names_.push_back(c.name() + "." + v.name);
      var_instance_.push_back(i);
      var_units_.push_back(v.unit.c_str());
      nominal_.push_back(v.nominal);
    }
    max_locals_ = std::max(max_locals_, nl);
  }
  ly_.resize(max_locals_);
  lyp_.resize(max_locals_);
  lf_.resize(max_locals_);
  jwork_.resize(2 * max_locals_);
  jf_.resize(max_locals_);
}

void Network::BuildPattern() {
  const int n = size();
  std::vector<std::pair<int, int>> entry;  // (column, row) of each in-pattern local entry
  size_t entries = 0;
  for (const LocalMap& lm : maps_) entries += static_cast<size_t>(lm.nl) * lm.nl;
  pos_store_.assign(entries, kNoEntry);
  weak_store_.clear();
  size_t at = 0;
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    const Pattern pattern = c.LocalPattern();
    const int nl = c.num_locals();
    maps_[i].pos = at;
    at += static_cast<size_t>(nl) * nl;
    maps_[i].weak = static_cast<int>(weak_store_.size());
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        if (pattern.IsWeak(r, k)) weak_store_.push_back(r * nl + k);
      }
    }
    maps_[i].num_weak = static_cast<int>(weak_store_.size()) - maps_[i].weak;
    const auto m = Edit(i);
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        if (m.row[r] < 0 || m.var[k] < 0) continue;
        if (!pattern.May(r, k)) {
          m.pos[r * nl + k] = kOutsidePattern;
          continue;
        }
        entry.push_back({m.var[k], m.row[r]});
        m.pos[r * nl + k] = kInPattern;
      }
    }
  }
  // Rows by column (a counting sort), each column's rows sorted and made unique.
  std::vector<size_t> start(n + 1, 0);
  for (const auto& [j, r] : entry) ++start[j + 1];
  for (int j = 0; j < n; ++j) start[j + 1] += start[j];
  std::vector<int> rows(entry.size());
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (const auto& [j, r] : entry) rows[fill[j]++] = r;
  entry = {};
  col_ptr_.assign(n + 1, 0);
  row_index_.clear();
  for (int j = 0; j < n; ++j) {
    const auto begin = rows.begin() + static_cast<std::ptrdiff_t>(start[j]);
    const auto end = rows.begin() + static_cast<std::ptrdiff_t>(start[j + 1]);
    std::sort(begin, end);
    row_index_.insert(row_index_.end(), begin, std::unique(begin, end));
    col_ptr_[j + 1] = static_cast<Index>(row_index_.size());
  }
  for (int i = 0; i < num_instances(); ++i) {
    const auto m = Edit(i);
    const int nl = static_cast<int>(m.var.size());
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        Index& pos = m.pos[r * nl + k];
        if (pos != kInPattern) continue;
        if (m.weight[r] == 0.0) {
          pos = kNoEntry;
          continue;
        }
        const int j = m.var[k];
        const auto begin = row_index_.begin() + col_ptr_[j];
        const auto end = row_index_.begin() + col_ptr_[j + 1];
        pos = std::lower_bound(begin, end, m.row[r]) - row_index_.begin();
      }
    }
  }
}

bool Network::Weak(int i, int r, int k) const {
  const auto m = View(i);
  const int code = r * static_cast<int>(m.var.size()) + k;
  return std::find(m.weak.begin(), m.weak.end(), code) != m.weak.end();
}

// dF/dy and dF/dy' at one point into the CSC values, from one jet evaluation per instance
// where both fit the lanes. An exact derivative outside a component's declared pattern
// would be dropped from the Jacobian without a word: the component is rejected (an
// InternalError, the component's bug).
void Network::SampleJacobians(const double* y, const double* yp, double* vy, double* vyp) const {
  std::fill(vy, vy + nnz(), 0.0);
  std::fill(vyp, vyp + nnz(), 0.0);
  const size_t block = static_cast<size_t>(max_locals_) * max_locals_;
  std::vector<double> dy(block), dyp(block);
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    const auto m = View(i);
    const int nl = c.num_locals();
    Gather(i, y, yp);
    c.LocalJacobians(0.0, false, nullptr, ly_.data(), lyp_.data(), dy.data(), dyp.data(), jwork_.data(), jf_.data());
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        const size_t rk = static_cast<size_t>(r) * nl + k;
        const Index pos = m.pos[rk];
        if (pos == kOutsidePattern) {
          for (int pass = 0; pass < 2; ++pass) {
            const double v = pass == 0 ? dy[rk] : dyp[rk];
            if (v == 0.0 || !std::isfinite(v)) continue;
            throw InternalError(c.declaration().type + " (" + c.path() + "): equation slot " + LocalName(c, r) +
                                " depends on " + LocalName(c, k) + (pass == 0 ? "" : "'") +
                                " outside its declared pattern (DeclarePattern)");
          }
        } else if (pos >= 0 && m.row[r] >= 0) {
          vy[pos] += m.weight[r] * dy[rk];
          vyp[pos] += m.weight[r] * dyp[rk];
        }
      }
    }
  }
}

void Network::Gather(int i, const double* y, const double* yp) const {
  const auto m = View(i);
  const int nl = static_cast<int>(m.var.size());
  for (int k = 0; k < nl; ++k) {
    const int j = m.var[k];
    ly_[k] = j >= 0 ? y[j] : 0.0;
    lyp_[k] = j >= 0 ? yp[j] : 0.0;
  }
}

// Instance i's equations added into f.
void Network::AddResidual(int i, double t, bool left, const double* y, const double* yp, double* f,
                          const Discrete* d) const {
  const auto m = View(i);
  Gather(i, y, yp);
  instances_[i].component->EvalResidual(t, left, ModesOf(i, d), ly_.data(), lyp_.data(), lf_.data());
  const int nl = static_cast<int>(m.var.size());
  for (int r = 0; r < nl; ++r) {
    if (m.row[r] >= 0) f[m.row[r]] += m.weight[r] * lf_[r];
  }
}

void Network::Residual(double t, const double* y, const double* yp, double* f, const Discrete* d,
                       const std::vector<int>* only) const {
  const int n = size();
  const bool left = d != nullptr && d->LeftLimit(t);
  for (int r = 0; r < n; ++r) f[r] = 0.0;
  if (only == nullptr) {
    for (int i = 0; i < num_instances(); ++i) {
      Prefetch(i + kPrefetchAhead);
      AddResidual(i, t, left, y, yp, f, d);
    }
    return;
  }
  const size_t count = only->size();
  for (size_t k = 0; k < count; ++k) {
    if (k + kPrefetchAhead < count) Prefetch((*only)[k + kPrefetchAhead]);
    AddResidual((*only)[k], t, left, y, yp, f, d);
  }
}

void Network::Jacobian(double t, const double* y, const double* yp, double alpha, double beta, double* values,
                       const Discrete* d) const {
  const bool left = d != nullptr && d->LeftLimit(t);
  std::fill(values, values + nnz(), 0.0);
  for (int i = 0; i < num_instances(); ++i) {
    const auto m = View(i);
    const ComponentBase& c = *instances_[i].component;
    const int nl = c.num_locals();
    Prefetch(i + kPrefetchAhead);
    Gather(i, y, yp);
    for (int col0 = 0; col0 < nl; col0 += kDualWidth) {
      c.EvalJets(t, left, ModesOf(i, d), ly_.data(), lyp_.data(), alpha, beta, col0, 0, jwork_.data(), jf_.data());
      const int ncols = std::min(kDualWidth, nl - col0);
      for (int r = 0; r < nl; ++r) {
        if (m.row[r] < 0) continue;
        const Index* pos = &m.pos[r * nl + col0];
        for (int k = 0; k < ncols; ++k) {
          if (pos[k] >= 0) values[pos[k]] += m.weight[r] * jf_[r].d[k];
        }
      }
    }
  }
}

void Network::ProbeStructure() {
  // The pattern of dF/dy and dF/dy' sampled at random points around the start
  // values: structural rank (is the system solvable at all?) and the
  // differential/algebraic split for IDA.
  const int n = size();
  std::vector<double> y(n), yp(n);
  Start(y.data(), yp.data());
  std::vector<double> base = y;
  // A signal without a declared magnitude takes that of its start value (at least 1).
  for (int j = 0; j < num_nodes_; ++j) {
    const PortRef& first = PortsOf(j)[0];
    if (!IsPhysical(instances_[first.instance].component->declaration().ports[first.port].domain) &&
        !signal_nominal_given_[j]) {
      nominal_[j] = std::max(1.0, std::abs(y[j]));
    }
  }
  std::vector<char> has_derivative(n, 0);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> vals_y(nnz()), vals_yp(nnz());
  std::vector<char> nz_y(nnz(), 0), nz_yp(nnz(), 0);  // sampled nonzeros of dF/dy and dF/dy'
  const auto nonzero = [](double v) { return v != 0.0 && std::isfinite(v); };
  for (int sample = 0; sample < 3; ++sample) {
    for (int j = 0; j < n; ++j) {
      y[j] = base[j] + nominal_[j] * u(rng);
      yp[j] = nominal_[j] * u(rng);
    }
    SampleJacobians(y.data(), yp.data(), vals_y.data(), vals_yp.data());
    for (int j = 0; j < n; ++j) {
      for (Index k = col_ptr_[j]; k < col_ptr_[j + 1]; ++k) {
        if (nonzero(vals_y[k])) nz_y[k] = 1;
        if (nonzero(vals_yp[k])) nz_yp[k] = has_derivative[j] = 1;
      }
    }
  }
  differential_.assign(n, 0.0);
  for (int j = 0; j < n; ++j) differential_[j] = has_derivative[j] ? 1.0 : 0.0;
  // The sampled pattern (a CSC subset of the declared one) for the structural rank.
  std::vector<Index> ap(n + 1, 0), ai;
  row_has_derivative_.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    for (Index k = col_ptr_[j]; k < col_ptr_[j + 1]; ++k) {  // rows in order, as the CSC pattern's
      if (nz_y[k] || nz_yp[k]) ai.push_back(row_index_[k]);
      if (nz_yp[k]) row_has_derivative_[row_index_[k]] = 1;
    }
    ap[j + 1] = static_cast<Index>(ai.size());
  }

  CheckStructuralRank(ap, ai);
  CheckIndexAndTerminations(nz_y, nz_yp);
}

// Every node determined by some equation, and the sampled pattern structurally
// nonsingular; else an InputError naming the variables and equations left over.
void Network::CheckStructuralRank(std::vector<Index>& ap, std::vector<Index>& ai) const {
  const int n = size();
  for (int j = 0; j < num_nodes_; ++j) {
    if (ap[j + 1] == ap[j]) {
      throw InputError("floating " + variable_owners(j) + ": no equation determines " + var_names_[j] +
                       "; connect it to a component that sets it (a source, a tank, a volume, a fixed flange)");
    }
  }
  if (ai.empty()) ai.push_back(0);
  std::vector<Index> match(n), work(5 * static_cast<size_t>(n) + 1);
  double done = 0.0;
  const Index rank = n == 0 ? 0 : btf_l_maxtrans(n, n, ap.data(), ai.data(), 0.0, &done, match.data(), work.data());
  if (rank < n) {
    std::vector<char> col_matched(n, 0);
    std::ostringstream rows, cols;
    int shown_rows = 0, shown_cols = 0;
    for (int r = 0; r < n; ++r) {
      if (match[r] >= 0 && match[r] < n) {
        col_matched[match[r]] = 1;
      } else if (shown_rows++ < 8) {
        rows << "\n    " << equation_name(r);
      }
    }
    for (int j = 0; j < n; ++j) {
      if (!col_matched[j] && shown_cols++ < 8) cols << "\n    " << var_names_[j] << "  (" << variable_owners(j) << ")";
    }
    throw InputError("structurally singular netlist: " + std::to_string(n) + " equations and unknowns, structural rank " +
                     std::to_string(rank) + ".\n  variables no equation determines:" + cols.str() +
                     "\n  equations left over:" + rows.str());
  }
}

void Network::CheckIndexAndTerminations(const std::vector<char>& nz_y, const std::vector<char>& nz_yp) {
  // Structural index 1: the system must be solvable for (y'_d, y_a), the
  // derivatives of the differential variables and the algebraic variables,
  // given the differential ones; i.e. [dF/dy'(:, d) | dF/dy(:, a)] is
  // structurally nonsingular. Entries a component calls weak do not count.
  const int n = size();
  std::vector<char> strong(nnz(), 0);
  for (int i = 0; i < num_instances(); ++i) {
    const auto m = View(i);
    const int nl = static_cast<int>(m.var.size());
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        const Index pos = m.pos[r * nl + k];
        if (pos >= 0 && !Weak(i, r, k)) strong[pos] = 1;
      }
    }
  }
  std::vector<Index> ap(n + 1, 0), ai;
  for (int j = 0; j < n; ++j) {
    for (Index k = col_ptr_[j]; k < col_ptr_[j + 1]; ++k) {
      if (differential_[j] != 0.0 ? nz_yp[k] != 0 : (nz_y[k] != 0 && strong[k] != 0)) ai.push_back(row_index_[k]);
    }
    ap[j + 1] = static_cast<Index>(ai.size());
  }
  if (ai.empty()) ai.push_back(0);
  std::vector<Index> match(n), work(5 * static_cast<size_t>(n) + 1);
  double done = 0.0;
  const Index rank = n == 0 ? 0 : btf_l_maxtrans(n, n, ap.data(), ai.data(), 0.0, &done, match.data(), work.data());
  suspect_.assign(num_nodes_, 0);
  if (rank < n) MarkSuspectNodes(SingularPart(n, ap, ai, match));
  CheckTerminations();
}

// The nodes next to the singular part: a node itself, or the nodes of a component whose
// internal variable or equation is in it.
void Network::MarkSuspectNodes(const std::vector<char>& singular) {
  const int n = size();
  std::vector<int> internal_owner(n, -1);
  for (int i = 0; i < num_instances(); ++i) {
    const auto m = View(i);
    for (size_t k = instances_[i].component->num_ports(); k < m.var.size(); ++k) internal_owner[m.var[k]] = i;
  }
  for (int j = 0; j < n; ++j) {
    if (!singular[j]) continue;
    if (j < num_nodes_) {
      suspect_[j] = 1;
      continue;
    }
    const int i = internal_owner[j];
    for (int p = 0; i >= 0 && p < instances_[i].component->num_ports(); ++p) {
      if (View(i).var[p] >= 0) suspect_[View(i).var[p]] = 1;
    }
  }
}

void Network::CheckTerminations() {
  const int n = size();
  // Terminations at the start values: errors (index 2 at a line end). The warnings about
  // slow modal convergence depend on the operating point: TerminationWarnings.
  std::vector<double> y(n), yp(n);
  Start(y.data(), yp.data());
  std::string errors;
  std::vector<char> driven(num_nodes_, 0);
  ForEachTermination(y.data(), &driven, [&](int i, int p, const Termination& t) {
    std::string error, warning;
    instances_[i].component->CheckTermination(p, t, error, warning);
    if (!error.empty()) errors += (errors.empty() ? "" : "\n") + instances_[i].component->path() + ": " + error;
  });
  for (int node = 0; node < num_nodes_ && errors.empty(); ++node) {
    if (suspect_[node] && driven[node]) errors = IndexTwoAdvice(suspect_, driven);
  }
  if (!errors.empty()) throw InputError(errors);
}

// Each physical port's view of the rest of its node at the state y (y' = 0), for the ports
// that need it: those of components that judge their terminations (transmission-line ends)
// and, when `driven` is asked for, those on structurally index-2 nodes.
// `driven` (per node, optional): the across variable is imposed by a component driven by
// a signal (a source varying in time).
void Network::ForEachTermination(const double* y_in, std::vector<char>* driven,
                                 const std::function<void(int, int, const Termination&)>& visit) const {
  std::vector<PortRef> ports;
  std::vector<char> needed(num_instances(), 0);  // on the node of a visited port
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    for (int p = 0; p < c.num_ports(); ++p) {
      const int node = View(i).var[p];
      if (node < 0 || !IsPhysical(c.declaration().ports[p].domain)) continue;
      if (!c.JudgesTerminations() && !(driven != nullptr && suspect_[node])) continue;
      ports.push_back({i, p});
      for (const PortRef& other : PortsOf(node)) needed[other.instance] = 1;
    }
  }
  if (ports.empty()) return;
  const TerminationBlocks blocks = BlocksOf(y_in, needed);
  for (const PortRef& port : ports) visit(port.instance, port.port, TerminationAt(port, blocks, driven));
}

// Per needed instance: the rows of its port slots (through) against every local, and every
// row against its port slots (does an equation of its own read the across?), np nl values
// each from the instance's offset in the flat arrays.
Network::TerminationBlocks Network::BlocksOf(const double* y_in, const std::vector<char>& needed) const {
  const int n = size();
  std::vector<double> y(y_in, y_in + n), yp(n, 0.0);
  TerminationBlocks b;
  b.at.assign(num_instances() + 1, 0);
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    b.at[i + 1] = b.at[i] + (needed[i] ? static_cast<size_t>(c.num_ports()) * c.num_locals() : 0);
  }
  b.jy.assign(b.at.back(), 0.0), b.jyp.assign(b.at.back(), 0.0), b.jcol.assign(b.at.back(), 0.0);
  std::vector<double> dy(static_cast<size_t>(max_locals_) * max_locals_), dyp(dy.size());
  for (int i = 0; i < num_instances(); ++i) {
    if (!needed[i]) continue;
    const ComponentBase& c = *instances_[i].component;
    const int nl = c.num_locals(), np = c.num_ports();
    Gather(i, y.data(), yp.data());
    c.LocalJacobians(0.0, false, nullptr, ly_.data(), lyp_.data(), dy.data(), dyp.data(), jwork_.data(), jf_.data());
    const auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
    for (int r = 0; r < nl; ++r) {
      for (int k = 0; k < nl; ++k) {
        const size_t rk = static_cast<size_t>(r) * nl + k;
        if (r < np) b.jy[b.at[i] + rk] = finite(dy[rk]), b.jyp[b.at[i] + rk] = finite(dyp[rk]);
        if (k < np) b.jcol[b.at[i] + static_cast<size_t>(r) * np + k] = finite(dy[rk]);
      }
    }
  }
  return b;
}

// What the port (i, p) sees of the rest of its node.
Termination Network::TerminationAt(const PortRef& port, const TerminationBlocks& b, std::vector<char>* driven) const {
  const int node = View(port.instance).var[port.port];
  Termination t;
  t.index_problem = suspect_[node] != 0;
  t.blocked = PortsOf(node).size() == 1;
  double g = 0.0;
  for (const PortRef& other : PortsOf(node)) {
    if (other.instance == port.instance && other.port == port.port) continue;
    const ComponentBase& o = *instances_[other.instance].component;
    const auto m = View(other.instance);
    const int nl = o.num_locals(), np = o.num_ports();
    const double w = instances_[other.instance].count;
    const double* jy = b.jy.data() + b.at[other.instance];
    const double* jyp = b.jyp.data() + b.at[other.instance];
    const double* jcol = b.jcol.data() + b.at[other.instance];
    bool reads_across = false, through_from_internal = false;
    const size_t row = static_cast<size_t>(other.port) * nl;
    for (int k = 0; k < nl; ++k) {
      if (m.var[k] == node) {
        g += w * jy[row + k];
        t.capacitance += w * jyp[row + k];
        for (int r = np; r < nl && k < np; ++r) reads_across |= jcol[static_cast<size_t>(r) * np + k] != 0.0;
      }
      // An algebraic internal variable in the through slot (a source's flow), not a state.
      if (k >= np && m.var[k] >= 0 && differential_[m.var[k]] == 0.0 && !Weak(other.instance, other.port, k)) {
        through_from_internal |= jy[row + k] != 0.0;
      }
    }
    t.across_imposed |= reads_across && through_from_internal;
    for (int q = 0; driven != nullptr && reads_across && through_from_internal && q < np; ++q) {
      (*driven)[node] |= o.declaration().ports[q].domain == Domain::kSignalIn && o.Connected(q);
    }
  }
  t.conductance = std::abs(g);
  return t;
}

std::vector<std::string> Network::TerminationWarnings(const double* y) const {
  std::vector<std::string> out;
  ForEachTermination(y, nullptr, [&](int i, int p, const Termination& t) {
    std::string error, warning;
    instances_[i].component->CheckTermination(p, t, error, warning);
    if (!warning.empty()) out.push_back(instances_[i].component->path() + ": " + warning);
  });
  return out;
}

// A structurally index-2 network that no component explained: name its nodes and the fix.
std::string Network::IndexTwoAdvice(const std::vector<char>& suspect, const std::vector<char>& driven) const {
  std::ostringstream msg;
  msg << "the network is a DAE of index 2 or higher, which IDA cannot integrate (it needs index 1):";
  int listed = 0;
  for (int node = 0; node < num_nodes_ && listed < 5; ++node) {
    const PortRef& first = PortsOf(node)[0];
    const Domain d = instances_[first.instance].component->declaration().ports[first.port].domain;
    if (!suspect[node] || !driven[node] || !IsPhysical(d)) continue;
    ++listed;
    msg << "\n  node " << var_names_[node] << " (" << variable_owners(node) << ")";
    if (d == Domain::kHydraulic) {
      msg << ": a pressure source driven by a signal imposes p on a capacitance (a volume, chamber or "
             "accumulator), whose flow V/beta dp/dt then follows the source's derivative. Put a restriction "
             "(hydraulic.Orifice or hydraulic.LaminarRestriction: the pipe) between source and capacitance, or "
             "drive it by a flow source";
    } else {
      msg << ": a position or angle source driven by a signal moves an inertia or damper, whose velocity then "
             "follows the source's derivative. Put a compliance (mechanical.Spring with a Damper) between them, "
             "or drive it by a force or torque";
    }
  }
  return msg.str();
}

void Network::Start(double* y, double* yp) const {
  const int n = size();
  std::vector<double> sy(n, std::nan("")), syp(n, std::nan(""));
  for (int i = 0; i < num_instances(); ++i) {
    const auto m = View(i);
    const int nl = static_cast<int>(m.var.size());
    std::vector<double> ly(nl, std::nan("")), lyp(nl, std::nan(""));
    instances_[i].component->StartInto(ly.data(), lyp.data());
    for (int k = 0; k < nl; ++k) {
      const int j = m.var[k];
      if (j < 0) continue;
      if (std::isnan(sy[j]) && !std::isnan(ly[k])) sy[j] = ly[k];
      if (std::isnan(syp[j]) && !std::isnan(lyp[k])) syp[j] = lyp[k];
    }
  }
  for (int j = 0; j < n; ++j) {
    y[j] = std::isnan(sy[j]) ? 0.0 : sy[j];
    yp[j] = std::isnan(syp[j]) ? 0.0 : syp[j];
  }
}

std::vector<double> Network::Breakpoints(double t0, double t1) const {
  std::vector<double> out;
  for (const InstanceSpec& inst : instances_) inst.component->Breakpoints(t0, t1, out);
  std::erase_if(out, [&](double t) { return t < t0 || t > t1; });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

std::uint64_t NamePrefix(std::string_view name) {
  std::uint64_t p = 0;
  for (std::size_t k = 0; k < 8; ++k) p = p << 8 | (k < name.size() ? static_cast<unsigned char>(name[k]) : 0u);
  return p;
}

}  // namespace

NameIndex::NameIndex(const std::vector<InstanceSpec>& instances) {
  entries_.resize(instances.size());
  for (std::size_t i = 0; i < instances.size(); ++i) {
    entries_[i] = {NamePrefix(instances[i].component->name()), static_cast<int>(i)};
  }
  std::sort(entries_.begin(), entries_.end(), [&](const Entry& a, const Entry& b) {
    if (a.prefix != b.prefix) return a.prefix < b.prefix;
    return instances[a.index].component->name() < instances[b.index].component->name();
  });
}

int NameIndex::Find(const std::vector<InstanceSpec>& instances, std::string_view name) const {
  const std::uint64_t prefix = NamePrefix(name);
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), prefix, [&](const Entry& e, std::uint64_t p) {
    if (e.prefix != p) return e.prefix < p;
    return std::string_view(instances[e.index].component->name()) < name;
  });
  if (it == entries_.end() || it->prefix != prefix) return -1;
  return instances[it->index].component->name() == name ? it->index : -1;
}

std::vector<int> NameIndex::Sorted() const {
  std::vector<int> sorted(entries_.size());
  for (std::size_t k = 0; k < entries_.size(); ++k) sorted[k] = entries_[k].index;
  return sorted;
}

int Network::FindInstance(const std::string& name) const { return by_name_.Find(instances_, name); }

std::string Network::NodePortNames(int node) const {
  std::string ports;
  for (const PortRef& r : PortsOf(node)) {
    ports += (ports.empty() ? "" : ", ") + PortName(*instances_[r.instance].component, r.port);
  }
  return ports;
}

std::string Network::variable_owners(int j) const {
  if (j < num_nodes_) return "node " + NodePortNames(j);
  return "component " + instances_[var_instance_[j - num_nodes_]].component->name();
}

std::string Network::equation_name(int row) const {
  if (row < num_nodes_) {
    const PortRef& first = PortsOf(row)[0];
    const Domain d = instances_[first.instance].component->declaration().ports[first.port].domain;
    if (!IsPhysical(d)) return "output equation of " + var_names_[row];
    return "sum of " + std::string(ThroughName(d)) + " at node (" + NodePortNames(row) + ")";
  }
  const std::string& owner = instances_[var_instance_[row - num_nodes_]].component->name();
  return owner + ": equation of " + var_names_[row].substr(owner.size() + 1);
}

Network::Probe Network::FindProbe(const std::string& name, bool derivative) const {
  // The longest prefix that names an instance (subcircuit instances have dotted names).
  int i = -1;
  size_t dot = std::string::npos;
  for (size_t pos = name.rfind('.'); pos != std::string::npos && pos > 0; pos = name.rfind('.', pos - 1)) {
    if ((i = FindInstance(name.substr(0, pos))) >= 0) {
      dot = pos;
      break;
    }
  }
  if (i < 0) {
    const size_t first = name.find('.');
    if (first == std::string::npos) {
      throw InputError("output '" + name + "': expected instance.port, instance.port.<p|q|s|f|...> or instance.variable");
    }
    std::vector<std::string> known;
    for (const InstanceSpec& spec : instances_) known.push_back(spec.component->name());
    throw InputError("output '" + name + "': no component instance named '" + name.substr(0, first) + "'" +
                     [&] {  // a plain instance, else a dotted one inside a subcircuit
                       const std::string plain = DidYouMean(name.substr(0, first), known);
                       return plain.empty() ? DidYouMean(name.substr(0, name.rfind('.')), known) : plain;
                     }());
  }
  const std::string inst_name = name.substr(0, dot);
  std::string rest = name.substr(dot + 1);
  const ComponentBase& c = *instances_[i].component;
  std::string sub;
  if (const size_t d2 = rest.find('.'); d2 != std::string::npos) {
    sub = rest.substr(d2 + 1);
    rest = rest.substr(0, d2);
  }
  for (int p = 0; p < c.num_ports(); ++p) {
    const PortDecl& pd = c.declaration().ports[p];
    if (pd.name != rest) continue;
    if (sub.empty() || sub == AcrossName(pd.domain)) {
      const int j = View(i).var[p];
      if (j < 0) throw InputError("output '" + name + "': input port is not connected");
      return Probe{derivative ? Probe::kDerivative : Probe::kVariable, j, p};
    }
    if (IsPhysical(pd.domain) && sub == ThroughName(pd.domain) && !derivative) {
      return Probe{Probe::kThrough, i, p};
    }
    throw InputError("output '" + name + "': port " + pd.name + " has '" + AcrossName(pd.domain) + "'" +
                     (IsPhysical(pd.domain) ? std::string(" and '") + ThroughName(pd.domain) + "'" : std::string()) +
                     ", not '" + sub + "'" +
                     DidYouMean(sub, {AcrossName(pd.domain), IsPhysical(pd.domain) ? ThroughName(pd.domain) : ""}));
  }
  for (int k = 0; k < c.num_vars(); ++k) {
    if (c.vars()[k].name == rest && sub.empty()) {
      return Probe{derivative ? Probe::kDerivative : Probe::kVariable, View(i).var[c.num_ports() + k], -1};
    }
  }
  std::string known;
  std::vector<std::string> names;
  for (const PortDecl& pd : c.declaration().ports) known += " " + pd.name, names.push_back(pd.name);
  for (const VarDecl& v : c.vars()) known += " " + v.name, names.push_back(v.name);
  throw InputError("output '" + name + "': " + c.declaration().type + " '" + inst_name + "' has no port or variable '" +
                   rest + "'" + DidYouMean(rest, names) + " (it has:" + known + ")");
}

double Network::LocalResidual(int instance, int local, double t, const double* y, const double* yp,
                              const Discrete* d) const {
  Gather(instance, y, yp);
  instances_[instance].component->EvalResidual(t, d != nullptr && d->LeftLimit(t), ModesOf(instance, d), ly_.data(),
                                               lyp_.data(), lf_.data());
  return View(instance).weight[local] * lf_[local];
}

double Network::Evaluate(const Probe& probe, double t, const double* y, const double* yp, const Discrete* d) const {
  switch (probe.kind) {
    case Probe::kVariable: return y[probe.index];
    case Probe::kDerivative: return yp[probe.index];
    case Probe::kThrough: return LocalResidual(probe.index, probe.port, t, y, yp, d);  // weight: the count
  }
  return 0.0;
}

namespace {
std::string PerSecond(const std::string& unit) {
  if (unit.empty()) return "1/s";
  if (unit == "1") return "1/s";
  return unit + "/s";
}
}  // namespace

std::string Network::ProbeUnit(const Probe& probe) const {
  switch (probe.kind) {
    case Probe::kVariable: return var_units_[probe.index];
    case Probe::kDerivative: return *var_units_[probe.index] == '\0' ? "" : PerSecond(var_units_[probe.index]);
    case Probe::kThrough: return ThroughUnit(instances_[probe.index].component->declaration().ports[probe.port].domain);
  }
  return "";
}

std::vector<Network::ProbeEntry> Network::ListProbes() const {
  std::vector<ProbeEntry> out;
  const auto derivative = [&](int j, const std::string& name, const std::string& doc) {
    if (j >= 0 && differential_[j] != 0.0) {
      out.push_back({"der(" + name + ")", ProbeUnit(Probe{Probe::kDerivative, j, -1}), "derivative", "d/dt of " + doc});
    }
  };
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    for (int p = 0; p < c.num_ports(); ++p) {
      const PortDecl& pd = c.declaration().ports[p];
      const int j = View(i).var[p];
      if (j < 0) continue;  // an unconnected optional input
      const std::string port = c.name() + "." + pd.name;
      if (!IsPhysical(pd.domain)) {
        out.push_back({port, "", "signal", pd.doc});
        continue;
      }
      const std::string across = port + "." + AcrossName(pd.domain);
      out.push_back({across, AcrossUnit(pd.domain), "across", "node " + var_names_[j] + ": " + pd.doc});
      out.push_back({port + "." + ThroughName(pd.domain), ThroughUnit(pd.domain), "through",
                     std::string(ThroughName(pd.domain)) + " into " + port});
      derivative(j, across, across);
    }
    for (int k = 0; k < c.num_vars(); ++k) {
      const VarDecl& v = c.vars()[k];
      const int j = View(i).var[c.num_ports() + k];
      out.push_back({c.name() + "." + v.name, var_units_[j], "internal", v.doc});
      derivative(j, c.name() + "." + v.name, v.doc);
    }
  }
  return out;
}

std::string Network::mode_name(int k) const {
  const ComponentBase& c = *instances_[mode_owner_[k]].component;
  return c.name() + "." + c.declaration().modes[k - mode_offset_[mode_owner_[k]]].name;
}

std::vector<double> Network::InitialModes(double t, const double* y, const double* yp, bool left_limit) const {
  std::vector<double> modes(num_modes_, 0.0);
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    if (c.num_modes() == 0) continue;
    Gather(i, y, yp);
    lg_.assign(c.num_modes(), 0.0);
    c.EvalResidual(t, left_limit, nullptr, ly_.data(), lyp_.data(), lf_.data(), lg_.data());
    const Locals<double> x(ly_.data(), lyp_.data(), c.num_ports(), t, left_limit);
    c.InitialModes(x, lg_.data(), modes.data() + mode_offset_[i]);
  }
  return modes;
}

void Network::Guards(double t, const double* y, const double* yp, const Discrete& d, double* g) const {
  std::fill(g, g + num_modes_, 1.0);  // a mode whose guard the residual skips stays valid
  for (int i : guarded_) {
    Gather(i, y, yp);
    instances_[i].component->EvalGuards(t, d.LeftLimit(t), ModesOf(i, &d), ly_.data(), lyp_.data(), lf_.data(),
                                        g + mode_offset_[i]);
  }
}

std::vector<int> Network::ApplyEvent(double t, const double* y, const double* yp, const bool* crossed,
                                     Discrete& d) const {
  std::vector<int> changed;
  for (int i = 0; i < num_instances(); ++i) {
    const ComponentBase& c = *instances_[i].component;
    const int off = mode_offset_[i];
    bool any = false;
    for (int k = 0; k < c.num_modes(); ++k) any |= crossed[off + k];
    if (!any) continue;
    Gather(i, y, yp);
    const Locals<double> x(ly_.data(), lyp_.data(), c.num_ports(), t, d.LeftLimit(t), d.modes.data() + off);
    std::vector<double> before(d.modes.begin() + off, d.modes.begin() + off + c.num_modes());
    c.OnEvent(x, crossed + off, d.modes.data() + off);
    for (int k = 0; k < c.num_modes(); ++k) {
      if (d.modes[off + k] != before[k] && !(std::isnan(before[k]) && std::isnan(d.modes[off + k]))) {
        changed.push_back(off + k);
      }
    }
  }
  return changed;
}

std::vector<std::string> Network::StartValueParameters(int row) const {
  std::vector<std::string> out;
  if (row < 0 || row >= num_nodes_) return out;
  const PortRef& first = PortsOf(row)[0];
  const std::string unit = AcrossUnit(instances_[first.instance].component->declaration().ports[first.port].domain);
  for (const PortRef& ref : PortsOf(row)) {
    for (const ParamDecl& p : instances_[ref.instance].component->declaration().params) {
      const bool start = p.name == "p0" || p.name == "s0" || p.name == "phi0";
      if (start && p.unit == unit) out.push_back(instances_[ref.instance].component->path() + ".params." + p.name);
    }
  }
  return out;
}

}  // namespace hydromech::core
