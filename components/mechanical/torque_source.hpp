#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Torque source turning its flange in +phi: through = -tau (tau from the signal input
/// when connected): a load torque on a drum, a motor.
class TorqueSource final : public core::Component<TorqueSource> {
 public:
  enum { kFlange, kIn };
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.TorqueSource",
      .doc = "Torque tau on the flange in the +phi direction; tau from the signal input tau_in [N m] when connected.",
      .ports = {{"flange", core::Domain::kRotational, "where the torque acts"},
                {"tau_in", core::Domain::kSignalIn, "torque [N m]", true}},
      .params = {{"tau", "N m", "torque when tau_in is not connected", 0.0}}};

  explicit TorqueSource(const core::Parameters& p) : Component(p), tau_(p.Real("tau")) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.through(kFlange) = -(Connected(kIn) ? x.in(kIn) : T(tau_));
  }

 private:
  double tau_;
};

}  // namespace hydromech::mechanical
