#pragma once
// The DAE the integrator sees: the network's unknowns less those a symbolic
// pre-pass settles without integration.
//  - constant: a row that depends linearly on one unknown only, not on y' nor t
//    (a tank's or a fixed flange's defining equation) fixes that unknown; both go.
//  - dangling: an algebraic unknown that only one remaining row reads (a source's
//    delivered flow, a fixed flange's reaction, a signal nobody reads) is computed
//    from that row when an output needs it; both go.
// The integrator's vector shrinks (17 -> 8 unknowns for the reduced brake system)
// while the components and the network stay as they are: residual and Jacobian are
// evaluated on the full vectors and the remaining rows and columns gathered.
#include <string>
#include <vector>

#include "core/network.hpp"

namespace hydromech::core {

class ReducedDae {
 public:
  using Index = Network::Index;

  /// y_start: full start values (constants are solved from it).
  ReducedDae(const Network& net, double t0, const std::vector<double>& y_start, bool enabled = true);

  int size() const { return static_cast<int>(vars_.size()); }
  int full_size() const { return net_.size(); }
  const Network& network() const { return net_; }
  /// Reduced index -> full variable index.
  const std::vector<int>& variables() const { return vars_; }
  const std::vector<double>& nominal() const { return identity_ ? net_.nominal() : nominal_; }
  const std::vector<double>& differential() const { return identity_ ? net_.differential() : differential_; }
  const std::vector<Index>& col_ptr() const { return identity_ ? net_.col_ptr() : col_ptr_; }
  const std::vector<Index>& row_index() const { return identity_ ? net_.row_index() : row_index_; }
  Index nnz() const { return static_cast<Index>(row_index().size()); }
  int num_constants() const { return num_constants_; }
  int num_dangling() const { return static_cast<int>(dangling_.size()); }
  /// The unknowns the reduction settled, "name (constant)" or "name (dangling)".
  const std::vector<std::string>& settled() const { return settled_; }

  void Reduce(const double* y_full, double* yr) const;
  /// Full vectors from reduced ones: constants filled in, dangling unknowns computed.
  void Expand(double t, const double* yr, const double* ypr, double* y, double* yp,
              const Discrete* d = nullptr) const;

  void Residual(double t, const double* yr, const double* ypr, double* fr, const Discrete* d = nullptr) const;
  void Jacobian(double t, const double* yr, const double* ypr, double alpha, double beta, double* values,
                const Discrete* d = nullptr) const;
  /// The network's guards (Network::Guards) at a reduced state.
  void Guards(double t, const double* yr, const double* ypr, const Discrete& d, double* g) const;

 private:
  void Scatter(const double* yr, const double* ypr) const;
  void SolveDangling(double t, double* y, const double* yp, const Discrete* d) const;

  const Network& net_;
  std::vector<int> vars_, rows_;          // reduced -> full
  std::vector<double> constant_value_;    // full; NaN unless constant
  struct Dangling {
    int row, var;
  };
  std::vector<Dangling> dangling_;        // in removal order
  std::vector<int> active_;               // instances feeding a remaining row (Residual evaluates only these)
  std::vector<Index> dangling_position_;  // full CSC position of (row, var)
  std::vector<double> nominal_, differential_;
  std::vector<Index> col_ptr_, row_index_, full_position_;  // reduced nnz -> full nnz
  std::vector<std::string> settled_;
  int num_constants_ = 0;
  bool identity_ = false;  // nothing removed: evaluations go straight to the network
  mutable std::vector<double> y_, yp_, f_, values_;
};

}  // namespace hydromech::core
