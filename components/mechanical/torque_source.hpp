#pragma once
#include "core/component.hpp"

namespace hydromech::mechanical {

/// Torque source turning its flange in +phi: through = -tau (tau from the signal input
/// when connected): a load torque on a drum, a motor.
class TorqueSource final : public core::Component<TorqueSource> {
 public:
  static constexpr core::RotationalPort kFlange{0, "flange", "where the torque acts"};
  static constexpr core::SignalIn kIn = core::SignalIn{1, "tau_in", "torque [N m]"}.Optional();
  static inline const core::RealParam kTau =
      core::Real("tau", "N m", "torque when tau_in is not connected").Default(0.0);
  static inline const core::Declaration kDeclaration{
      .type = "mechanical.TorqueSource",
      .doc = "Torque tau on the flange in the +phi direction; tau from the signal input tau_in [N m] when connected.",
      .ports = {kFlange, kIn},
      .params = {kTau}};

  explicit TorqueSource(const core::Parameters& p) : Component(p), tau_(p.Get(kTau)) {}

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    eq.torque(kFlange) = -(Connected(kIn) ? x.in(kIn) : T(tau_));
  }

 private:
  double tau_;
};

}  // namespace hydromech::mechanical
