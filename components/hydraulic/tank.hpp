#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Tank (reservoir) at constant pressure: p_a = p.
class Tank final : public core::Component<Tank> {
 public:
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Tank",
      .doc = "Reservoir at constant (gauge) pressure p; absorbs or delivers any flow q.",
      .ports = {{"a", core::Domain::kHydraulic, "connection"}},
      .params = {{"p", "Pa", "tank pressure (gauge)", 0.0}},
      .vars = {{"q", "m^3/s", "flow delivered into port a", 1e-4}}};

  explicit Tank(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(0) = (x.across(0) - p_) / 1e5;
    eq.through(0) = -x.var(0);
  }
  void Start(double* y, double* yp) const override;
  // The pressure equation reads p only; the port's flow is q only.
  bool MayDepend(int r, int c) const override { return r == 0 ? c == 1 : c == 0; }

 private:
  double p_;
};

}  // namespace hydromech::hydraulic
