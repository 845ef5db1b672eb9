#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Tank (reservoir) at constant pressure: p_a = p.
class Tank final : public core::Component<Tank> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "connection"};
  static constexpr core::Var kQ{0, "q", "m^3/s", "flow delivered into port a", 1e-4};
  static inline const core::RealParam kP = core::Real("p", "Pa", "tank pressure (gauge)").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.Tank",
      .doc = "Reservoir at constant (gauge) pressure p; absorbs or delivers any flow q.",
      .ports = {kA},
      .params = {kP},
      .vars = {kQ}};

  explicit Tank(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.internal(kQ) = (x.p(kA) - p_) / 1e5;
    eq.flow(kA) = -x.var(kQ);
  }
  void Start(core::StartValues& s) const override { s.p(kA) = p_; }
  // The pressure equation reads p only; the port's flow is q only.
  void DeclarePattern(core::Pattern& p) const override {
    p.Only(kQ, {kA});
    p.Only(kA, {kQ});
  }

 private:
  double p_;
};

}  // namespace hydromech::hydraulic
