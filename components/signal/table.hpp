#pragma once
#include <vector>

#include "core/component.hpp"

namespace hydromech::signal {

/// Time table y(t) from points [[t0, y0], [t1, y1], ...] (t increasing), with
/// "hold" (piecewise constant, y_i on [t_i, t_i+1)) or "linear" interpolation;
/// held constant outside the table. Every t_i is a solver breakpoint.
class Table final : public core::Component<Table> {
 public:
  static constexpr core::SignalOut kY{0, "y", "output"};
  static inline const core::TableParam kPoints = core::Rows("points", "", "[[t, y], ...], t in s, increasing");
  static inline const core::TextParam kInterpolation =
      core::Text("interpolation", "hold or linear").Default("linear").OneOf({"hold", "linear"});
  static inline const core::Declaration kDeclaration{
      .type = "signal.Table",
      .doc = "Table y(t) from points [[t, y], ...]; interpolation \"hold\" or \"linear\"; "
             "constant outside; each t_i is a breakpoint.",
      .ports = {kY},
      .params = {kPoints, kInterpolation}};

  explicit Table(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.output(kY) = x.out(kY) - Value(x.time(), x.left_limit());
  }
  double Value(double t, bool left) const;
  void Start(core::StartValues& s) const override { s.out(kY) = Value(t_.front(), false); }
  void Breakpoints(double t0, double t1, std::vector<double>& out) const override;
  double OutputNominal(int) const override;

 private:
  std::vector<double> t_, y_;
  bool hold_;
};

}  // namespace hydromech::signal
