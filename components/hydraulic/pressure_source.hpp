#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Ideal pressure source: p_a = P, or p_a = u when the signal input is connected.
///   internal q: flow delivered into the network, through(a) = -q.
/// Ports: a (hydraulic), p_in (optional signal input [Pa]).
class PressureSource final : public core::Component<PressureSource> {
 public:
  enum { kA, kIn };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.PressureSource",
      .doc = "Ideal pressure source: p_a = p (or the signal input p_in [Pa] when connected). "
             "Delivers whatever flow q the network takes.",
      .ports = {{"a", core::Domain::kHydraulic, "outlet"},
                {"p_in", core::Domain::kSignalIn, "pressure set point [Pa]", true}},
      .params = {{"p", "Pa", "pressure (gauge) when p_in is not connected", 0.0}},
      .vars = {{"q", "m^3/s", "flow delivered into port a", 1e-4}}};

  explicit PressureSource(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T target = Connected(kIn) ? x.in(kIn) : T(p_);
    eq.internal(0) = (x.across(kA) - target) / 1e5;  // scaled to bar
    eq.through(kA) = -x.var(0);
  }
  void Start(double* y, double* yp) const override;
  // Slots: a, p_in, q. The pressure equation reads p_a (and p_in); the port's flow is q.
  bool MayDepend(int r, int c) const override { return r == kA ? c == 2 : c != 2; }

 private:
  double p_;
};

}  // namespace hydromech::hydraulic
