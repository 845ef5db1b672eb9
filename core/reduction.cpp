#include "core/reduction.hpp"

#include <algorithm>
#include <cmath>

namespace hydromech::core {

namespace {
constexpr int kDanglingSweeps = 8;  // SolveDangling: sweeps at most
}  // namespace

ReducedDae::ReducedDae(const Network& net, double t0, const std::vector<double>& y_start, bool enabled)
    : net_(net) {
  const int n = net.size();
  if (!enabled) {  // the network as it is: no copies of its pattern, nominal values or vectors
    vars_.resize(n);
    for (int j = 0; j < n; ++j) vars_[j] = j;
    rows_ = vars_;
    identity_ = true;
    return;
  }
  constant_value_.assign(n, std::nan(""));
  y_.assign(n, 0.0);
  yp_.assign(n, 0.0);
  f_.assign(n, 0.0);
  values_.assign(net.nnz(), 0.0);
  // Structure by rows, from the declared pattern (MayDepend): the sampled one could
  // miss a dependence that a piecewise law has only in some regions.
  std::vector<std::vector<int>> row_cols(n), col_rows(n);
  for (int j = 0; j < n; ++j) {
    for (Index k = net.col_ptr()[j]; k < net.col_ptr()[j + 1]; ++k) {
      row_cols[net.row_index()[k]].push_back(j);
      col_rows[j].push_back(static_cast<int>(net.row_index()[k]));
    }
  }
  std::vector<char> var_on(n, 1), row_on(n, 1);
  std::vector<double> y = y_start;
  const auto active_cols = [&](int r) {
    std::vector<int> c;
    for (int j : row_cols[r]) {
      if (var_on[j]) c.push_back(j);
    }
    return c;
  };
  // Constants come only from internal equations of components without signal ports or
  // breakpoints (tanks, fixed flanges, constant sources): inputs may vary in time in ways
  // that samples of t cannot prove absent.
  // The owner (instance, local) of each such row: its value costs one instance, not the
  // whole residual (a network of many tanks or fixed flanges stays linear in its size).
  std::vector<char> time_free_row(n, 0);
  std::vector<std::pair<int, int>> row_owner(n, {-1, -1});
  for (int i = 0; i < net.num_instances(); ++i) {
    const ComponentBase& c = net.component(i);
    bool free = true;
    for (int p = 0; p < c.num_ports(); ++p) free &= IsPhysical(c.declaration().ports[p].domain) || !c.Connected(p);
    std::vector<double> bp;
    c.Breakpoints(t0, t0, bp);  // a source with a breakpoint at its start varies in time
    free &= bp.empty() && enabled;
    if (!free) continue;
    for (int k = 0; k < c.num_vars(); ++k) {
      const int j = net.LocalVariable(i, c.num_ports() + k);
      if (j >= 0) {
        time_free_row[j] = 1;  // internal row index = its variable's index
        row_owner[j] = {i, c.num_ports() + k};
      }
    }
  }
  // Unknowns a guard may read stay integrated: the root function sees only those. A
  // component's own signal outputs are not among them (their equation is its own).
  std::vector<char> guard_read(n, 0);
  for (int i = 0; i < net.num_instances(); ++i) {
    const ComponentBase& c = net.component(i);
    if (c.num_modes() == 0) continue;
    for (int k = 0; k < c.num_locals(); ++k) {
      if (k < c.num_ports() && c.declaration().ports[k].domain == Domain::kSignalOut) continue;
      if (const int j = net.LocalVariable(i, k); j >= 0) guard_read[j] = 1;
    }
  }
  bool changed = enabled;
  while (changed) {
    changed = false;
    // Constants: one active unknown, linear, no y', no t.
    for (int r = 0; r < n; ++r) {
      if (!row_on[r] || net.row_has_derivative()[r] || !time_free_row[r]) continue;
      const std::vector<int> c = active_cols(r);
      if (c.size() != 1) continue;
      const int j = c[0];  // a differential one too: its y' is then 0 (a fixed flange's s under a damper)
      const auto row_value = [&, owner = row_owner[r]](double t) {
        return net.LocalResidual(owner.first, owner.second, t, y.data(), yp_.data());
      };
      const double h = net.nominal()[j], y0 = y[j];
      const double f0 = row_value(t0);
      y[j] = y0 + h;
      const double f1 = row_value(t0);
      y[j] = y0 + 2.0 * h;
      const double f2 = row_value(t0);
      y[j] = y0;
      const double slope = (f1 - f0) / h;
      const double scale = std::abs(f0) + std::abs(f1) + std::abs(f2);
      if (slope == 0.0 || std::abs(f2 - 2.0 * f1 + f0) > 1e-12 * scale) continue;  // not linear
      if (std::abs(row_value(t0 + 1.2345) - f0) > 1e-14 * scale ||
          std::abs(row_value(t0 + 123.45) - f0) > 1e-14 * scale) {
        continue;  // depends on time
      }
      y[j] = y0 - f0 / slope;
      constant_value_[j] = y[j];
      var_on[j] = row_on[r] = 0;
      ++num_constants_;
      changed = true;
    }
    // Dangling: an algebraic unknown read by one active row only.
    for (int j = 0; j < n; ++j) {
      if (!var_on[j] || net.differential()[j] != 0.0 || guard_read[j]) continue;
      int only = -1, count = 0;
      for (int r : col_rows[j]) {
        if (row_on[r]) {
          only = r;
          ++count;
        }
      }
      if (count != 1) continue;
      dangling_.push_back({only, j});
      var_on[j] = row_on[only] = 0;
      changed = true;
    }
  }
  for (int j = 0; j < n; ++j) {
    if (var_on[j]) vars_.push_back(j);
    if (row_on[j]) rows_.push_back(j);
  }
  for (int j = 0; j < n; ++j) {
    if (!var_on[j]) {
      settled_.push_back(net.variable_names()[j] + (std::isnan(constant_value_[j]) ? " (dangling)" : " (constant)"));
    }
  }
  // Square by construction: each step removes one unknown and one row.
  std::vector<int> reduced_row(n, -1);
  for (size_t k = 0; k < rows_.size(); ++k) reduced_row[rows_[k]] = static_cast<int>(k);
  // The instances that feed a remaining row; the others (a tank, a fixed flange, a source
  // whose flow is dangling) only feed removed rows, and the integrator's residual skips them.
  for (int i = 0; i < net.num_instances(); ++i) {
    for (int k = 0; k < net.component(i).num_locals(); ++k) {
      if (const int r = net.LocalRow(i, k); r >= 0 && reduced_row[r] >= 0) {
        active_.push_back(i);
        break;
      }
    }
  }
  col_ptr_.assign(vars_.size() + 1, 0);
  for (size_t c = 0; c < vars_.size(); ++c) {
    const int j = vars_[c];
    nominal_.push_back(net.nominal()[j]);
    differential_.push_back(net.differential()[j]);
    for (Index k = net.col_ptr()[j]; k < net.col_ptr()[j + 1]; ++k) {
      const int r = reduced_row[net.row_index()[k]];
      if (r < 0) continue;
      row_index_.push_back(r);
      full_position_.push_back(k);
    }
    col_ptr_[c + 1] = static_cast<Index>(row_index_.size());
  }
  for (int j = 0; j < n; ++j) y_[j] = std::isnan(constant_value_[j]) ? y_start[j] : constant_value_[j];
  for (const Dangling& d : dangling_) {
    const auto begin = net.row_index().begin() + net.col_ptr()[d.var];
    const auto end = net.row_index().begin() + net.col_ptr()[d.var + 1];
    dangling_position_.push_back(std::lower_bound(begin, end, d.row) - net.row_index().begin());
  }
  // Nothing removed: rows, unknowns and nonzeros in the network's own order.
  identity_ = static_cast<int>(vars_.size()) == n;
}

void ReducedDae::Reduce(const double* y_full, double* yr) const {
  if (identity_) return void(std::copy(y_full, y_full + vars_.size(), yr));
  for (size_t c = 0; c < vars_.size(); ++c) yr[c] = y_full[vars_[c]];
}

void ReducedDae::Scatter(const double* yr, const double* ypr) const {
  for (size_t c = 0; c < vars_.size(); ++c) {
    y_[vars_[c]] = yr[c];
    yp_[vars_[c]] = ypr[c];
  }
}

void ReducedDae::Residual(double t, const double* yr, const double* ypr, double* fr, const Discrete* d) const {
  if (identity_) return net_.Residual(t, yr, ypr, fr, d);
  Scatter(yr, ypr);
  net_.Residual(t, y_.data(), yp_.data(), f_.data(), d, &active_);
  for (size_t k = 0; k < rows_.size(); ++k) fr[k] = f_[rows_[k]];
}

void ReducedDae::Jacobian(double t, const double* yr, const double* ypr, double alpha, double beta, double* values,
                          const Discrete* d) const {
  if (identity_) return net_.Jacobian(t, yr, ypr, alpha, beta, values, d);
  Scatter(yr, ypr);
  net_.Jacobian(t, y_.data(), yp_.data(), alpha, beta, values_.data(), d);
  for (size_t k = 0; k < full_position_.size(); ++k) values[k] = values_[full_position_[k]];
}

void ReducedDae::Guards(double t, const double* yr, const double* ypr, const Discrete& d, double* g) const {
  if (identity_) return net_.Guards(t, yr, ypr, d, g);
  Scatter(yr, ypr);
  net_.Guards(t, y_.data(), yp_.data(), d, g);
}

void ReducedDae::SolveDangling(double t, double* y, const double* yp, const Discrete* disc) const {
  // Each dangling unknown from its row: y_var -= F_row / (dF_row/dy_var), all of them from
  // one residual evaluation per sweep, the slopes from one Jacobian (exact for the rows of
  // sources, reactions and signal outputs, which are linear in their unknown; a chord step
  // otherwise). A dangling unknown may feed another one's row: sweep until no step is
  // above round-off (a chain of k such unknowns takes k + 1 sweeps).
  if (dangling_.empty()) return;
  net_.Jacobian(t, y, yp, 1.0, 0.0, values_.data(), disc);
  for (int sweep = 0; sweep < kDanglingSweeps; ++sweep) {
    net_.Residual(t, y, yp, f_.data(), disc);
    bool moved = false;
    for (size_t d = 0; d < dangling_.size(); ++d) {
      const Dangling& dg = dangling_[d];
      const double slope = values_[dangling_position_[d]];
      if (slope == 0.0 || !std::isfinite(slope)) continue;
      const double step = f_[dg.row] / slope;
      y[dg.var] -= step;
      moved |= std::abs(step) > 1e-14 * std::max(std::abs(y[dg.var]), net_.nominal()[dg.var]);
    }
    if (!moved) return;
  }
}

void ReducedDae::Expand(double t, const double* yr, const double* ypr, double* y, double* yp,
                        const Discrete* d) const {
  if (identity_) {
    std::copy(yr, yr + vars_.size(), y);
    std::copy(ypr, ypr + vars_.size(), yp);
    return;
  }
  Scatter(yr, ypr);
  std::copy(y_.begin(), y_.end(), y);
  std::copy(yp_.begin(), yp_.end(), yp);
  SolveDangling(t, y, yp, d);
  for (const Dangling& d : dangling_) y_[d.var] = y[d.var];  // next start guess
}

}  // namespace hydromech::core
