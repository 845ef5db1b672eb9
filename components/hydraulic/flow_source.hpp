#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Ideal flow source: delivers Q into the network at port a whatever the pressure,
/// through(a) = -Q, with Q = q or the signal input q_in [m^3/s] when connected.
/// A flow source imposes the flow: it must not feed a port whose flow is already
/// an output (a transmission line's pressure-input end); put a volume between.
class FlowSource final : public core::Component<FlowSource> {
 public:
  static constexpr core::HydraulicPort kA{0, "a", "outlet"};
  static constexpr core::SignalIn kIn = core::SignalIn{1, "q_in", "flow set point [m^3/s]"}.Optional();
  static inline const core::RealParam kQ =
      core::Real("q", "m^3/s", "delivered flow when q_in is not connected").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.FlowSource",
      .doc = "Ideal flow source: delivers q (or the signal input q_in [m^3/s] when connected) into port a, "
             "through(a) = -q, at any pressure.",
      .ports = {kA, kIn},
      .params = {kQ}};

  explicit FlowSource(const core::Parameters& p) : Component(p), q_(p.Get(kQ)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.flow(kA) = -(Connected(kIn) ? x.in(kIn) : T(q_));
  }

 private:
  double q_;
};

}  // namespace hydromech::hydraulic
