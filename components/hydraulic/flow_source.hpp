#pragma once
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Ideal flow source: delivers Q into the network at port a whatever the pressure,
/// through(a) = -Q, with Q = q or the signal input q_in [m^3/s] when connected.
/// A flow source imposes the flow: it must not feed a port whose flow is already
/// an output (a transmission line's pressure-input end); put a volume between.
class FlowSource final : public core::Component<FlowSource> {
 public:
  enum { kA, kIn };
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.FlowSource",
      .doc = "Ideal flow source: delivers q (or the signal input q_in [m^3/s] when connected) into port a, "
             "through(a) = -q, at any pressure.",
      .ports = {{"a", core::Domain::kHydraulic, "outlet"},
                {"q_in", core::Domain::kSignalIn, "flow set point [m^3/s]", true}},
      .params = {{"q", "m^3/s", "delivered flow when q_in is not connected", 0.0}}};

  explicit FlowSource(const core::Parameters& p) : Component(p), q_(p.Real("q")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(kA) = -(Connected(kIn) ? x.in(kIn) : T(q_));
  }

 private:
  double q_;
};

}  // namespace hydromech::hydraulic
