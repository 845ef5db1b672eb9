#pragma once
#include <vector>

#include "core/component.hpp"

namespace hydromech::signal {

/// Time table y(t) from points [[t0, y0], [t1, y1], ...] (t increasing), with
/// "hold" (piecewise constant, y_i on [t_i, t_i+1)) or "linear" interpolation;
/// held constant outside the table. Every t_i is a solver breakpoint.
class Table final : public core::Component<Table> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "signal.Table",
      .doc = "Table y(t) from points [[t, y], ...]; interpolation \"hold\" or \"linear\"; "
             "constant outside; each t_i is a breakpoint.",
      .ports = {{"y", core::Domain::kSignalOut, "output"}},
      .params = {{"points", "", "[[t, y], ...], t in s, increasing", core::kRequired, -core::kInf, core::kInf,
                  core::ParamKind::kTable},
                 {"interpolation", "", "hold or linear", core::kRequired, -core::kInf, core::kInf,
                  core::ParamKind::kText, "linear"}}};

  explicit Table(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(0) = x.in(0) - Value(x.time(), x.left_limit());
  }
  double Value(double t, bool left) const;
  void Start(double* y, double*) const override { y[0] = Value(t_.front(), false); }
  void Breakpoints(double t0, double t1, std::vector<double>& out) const override;
  double OutputNominal(int) const override;

 private:
  std::vector<double> t_, y_;
  bool hold_;
};

}  // namespace hydromech::signal
