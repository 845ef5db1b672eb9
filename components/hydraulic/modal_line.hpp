#pragma once
// hydraulic.ModalLine: a hydraulic transmission line as N Galerkin modes
// (spec transmission-lines.md 1.5-1.8; docs/transmission-lines.md).
#include <string>
#include <vector>

#include "components/hydraulic/line_math.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Modal transmission line of length L and inner radius r; port a at x = 0, b at x = L,
/// q into the line at each port; P1 = p_a, Q1 = q_a, P2 = p_b, Q2 = -q_b (spec 0).
/// The form fixes the causality of the ends (1.4, 1.8.3):
///   PQ (mixed A): pressure-input a, flow-input b. States per mode k (lambda_k = (k - 1/2) pi,
///      sigma_k = (-1)^(k+1)): C pi_k' = lambda_k theta_k - 2 sigma_k Q2,
///      I theta_k' = 2 P1 - lambda_k pi_k - R theta_k - R_p,k (theta_k - w_k), w_k' = a_k (theta_k - w_k);
///      Q1 = sum theta_k + (1 - g_N) Q2, P2 = sum sigma_k pi_k + (1 - g_N) P1 - (1 - h_N) R Q2 (1.7.1, 1.5.3).
///   QP (mixed B): the mirror image (pressure-input b, flow-input a).
///   PP (admittance, Y): both ends pressure-input; rigid-column mode 0 plus mu_k = k pi modes (1.7.2).
///   QQ (impedance, Z): both ends flow-input; capacitance mode 0 plus mu_k modes, series
///      resistances R_c = R (1 - hZ_N) / 2 at the ends (1.7.2, 1.5.3).
/// Friction: lossless (R = 0), linear (Poiseuille R), dissipative (default): per mode a parallel
/// R-L element R_p,k s / (s + a_k) matched so that the mode's pole is the exact Bessel-model pole
/// (1.6, 1.7.3). The static correction (default on) makes the DC gains exact (1.5.3).
/// Structural rules (1.8.1), checked at load time: a pressure-input end's flow is an output without
/// feedthrough, so it must not meet a flow source, a blocked end or another flow-output port.
class ModalLine final : public core::Component<ModalLine> {
 public:
  using Form = line::Form;
  static constexpr Form kPP = Form::kPP, kQQ = Form::kQQ, kPQ = Form::kPQ, kQP = Form::kQP;
  enum { kA, kB };
  static const core::Declaration kDeclaration;

  explicit ModalLine(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    switch (form_) {
      case kPQ:
      case kQP: Mixed(x, eq); break;
      case kPP: Admittance(x, eq); break;
      case kQQ: Impedance(x, eq); break;
    }
  }

  void Start(double* y, double* yp) const override;
  bool MayDepend(int r, int c) const override;
  bool WeakDependence(int r, int c) const override;
  void CheckTermination(int port, const core::Termination& t, std::string& error, std::string& warning) const override;

  const line::LineConstants& constants() const { return k_; }
  Form form() const { return form_; }
  line::Friction friction() const { return friction_; }
  int modes() const { return n_; }
  /// Per mode k = 1..N (index k-1): eigenvalue (lambda_k or mu_k), R_p,k [Pa s/m^3], a_k [1/s].
  const std::vector<double>& eigenvalues() const { return lam_; }
  const std::vector<double>& friction_resistance() const { return rp_; }
  const std::vector<double>& friction_rate() const { return ra_; }
  double g_correction() const { return cg_; }  // 1 - g_N (0 without the static correction)
  double h_correction() const { return ch_; }  // 1 - h_N
  double end_resistance() const { return rc_; }  // R_c of the QQ form

 private:
  // Local slot kinds.
  enum Slot { sPortA, sPortB, sFlow1, sFlow2, sTheta0, sW0, sPi0, sPi, sTheta, sW };
  struct SlotInfo {
    Slot slot;
    int mode;  // 1..N for sPi/sTheta/sW
  };
  SlotInfo Describe(int local) const;
  int PiIndex(int k) const { return first_mode_ + (k - 1) * per_mode_; }

  static constexpr double kPref = 1e5;  // pressure scale of the equations [Pa]

  template <typename T>
  T ModeFriction(const T& theta, const T& w, int k) const {
    return k_.R * theta + (has_w_ ? rp_[k - 1] * (theta - w) : T(0.0));
  }

  template <typename T>
  void Mixed(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const int pin = form_ == kPQ ? kA : kB, pout = form_ == kPQ ? kB : kA;
    const T& p1 = x.across(pin);
    const T& p2 = x.across(pout);
    const T q2 = sgn_ * x.var(0);  // flow out of the (possibly mirrored) line at its flow-input end
    T sum_theta(0.0), sum_pi(0.0);
    for (int k = 1; k <= n_; ++k) {
      const int i = PiIndex(k) - 2;  // var index of pi_k
      const T& pi = x.var(i);
      const T& th = x.var(i + 1);
      const T w = has_w_ ? x.var(i + 2) : T(0.0);
      const double lam = lam_[k - 1], sigma = (k % 2 == 1) ? 1.0 : -1.0;
      eq.internal(i) = (k_.T * x.var_dot(i) - lam * k_.Z0 * th + 2.0 * sigma * k_.Z0 * q2) / kPref;
      eq.internal(i + 1) = (k_.I * x.var_dot(i + 1) - 2.0 * p1 + lam * pi + ModeFriction(th, w, k)) / kPref;
      if (has_w_) eq.internal(i + 2) = (x.var_dot(i + 2) / ra_[k - 1] - th + w) * (k_.Z0 / kPref);
      sum_theta += th;
      sum_pi += sigma * pi;
    }
    eq.through(pin) = sum_theta + cg_ * q2 + (cres_ > 0.0 ? cres_ * x.across_dot(pin) : T(0.0));
    eq.through(pout) = -q2;
    eq.internal(0) = (p2 - sum_pi - cg_ * p1 + ch_ * k_.R * q2) / kPref;
  }

  template <typename T>
  void Admittance(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& p1 = x.across(kA);
    const T& p2 = x.across(kB);
    const T& th0 = x.var(0);
    const T w0 = has_w_ ? x.var(1) : T(0.0);
    eq.internal(0) = (k_.I * x.var_dot(0) - (p1 - p2) + k_.R * th0 + (has_w_ ? rp0_ * (th0 - w0) : T(0.0))) / kPref;
    if (has_w_) eq.internal(1) = (x.var_dot(1) / ra0_ - th0 + w0) * (k_.Z0 / kPref);
    T q1 = th0, q2 = th0;
    for (int k = 1; k <= n_; ++k) {
      const int i = PiIndex(k) - 2;
      const T& pi = x.var(i);
      const T& th = x.var(i + 1);
      const T w = has_w_ ? x.var(i + 2) : T(0.0);
      const double mu = lam_[k - 1], sk = (k % 2 == 0) ? 1.0 : -1.0;  // (-1)^k
      eq.internal(i) = (k_.T * x.var_dot(i) - mu * k_.Z0 * th) / kPref;
      eq.internal(i + 1) = (k_.I * x.var_dot(i + 1) - 2.0 * (p1 - sk * p2) + mu * pi + ModeFriction(th, w, k)) / kPref;
      if (has_w_) eq.internal(i + 2) = (x.var_dot(i + 2) / ra_[k - 1] - th + w) * (k_.Z0 / kPref);
      q1 += th;
      q2 += sk * th;
    }
    eq.through(kA) = q1 + (cres_ > 0.0 ? cres_ * x.across_dot(kA) : T(0.0));
    eq.through(kB) = -q2 + (cres_ > 0.0 ? cres_ * x.across_dot(kB) : T(0.0));
  }

  template <typename T>
  void Impedance(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& q1 = x.var(0);
    const T& q2 = x.var(1);
    const T& pi0 = x.var(2);
    eq.internal(2) = (k_.T * x.var_dot(2) - k_.Z0 * (q1 - q2)) / kPref;
    T p1 = pi0, p2 = pi0;
    for (int k = 1; k <= n_; ++k) {
      const int i = PiIndex(k) - 2;
      const T& pi = x.var(i);
      const T& th = x.var(i + 1);
      const T w = has_w_ ? x.var(i + 2) : T(0.0);
      const double mu = lam_[k - 1], sk = (k % 2 == 0) ? 1.0 : -1.0;
      eq.internal(i) = (k_.T * x.var_dot(i) - 2.0 * k_.Z0 * (q1 - sk * q2) + mu * k_.Z0 * th) / kPref;
      eq.internal(i + 1) = (k_.I * x.var_dot(i + 1) - mu * pi + ModeFriction(th, w, k)) / kPref;
      if (has_w_) eq.internal(i + 2) = (x.var_dot(i + 2) / ra_[k - 1] - th + w) * (k_.Z0 / kPref);
      p1 += pi;
      p2 += sk * pi;
    }
    eq.through(kA) = q1;
    eq.through(kB) = -q2;
    eq.internal(0) = (x.across(kA) - p1 - rc_ * q1) / kPref;
    eq.internal(1) = (x.across(kB) - p2 + rc_ * q2) / kPref;
  }

  line::LineConstants k_;
  Form form_;
  line::Friction friction_;
  int n_;
  bool has_w_;
  int per_mode_;    // 2 or 3 states per mode
  int first_mode_;  // local index of pi_1
  std::vector<double> lam_, rp_, ra_;
  double rp0_ = 0.0, ra0_ = 1.0;  // PP mode 0 friction
  double cg_ = 0.0, ch_ = 0.0, rc_ = 0.0;
  double cres_ = 0.0;  // residual end compliance [m^3/Pa] (end_compliance = 1)
  double sgn_ = 1.0;   // var 0 of the mixed forms: Q2 (PQ) or Q1 = -Q2 of the mirrored line (QP)
  double p0_, q0_;
  bool p0_given_;
};

}  // namespace hydromech::hydraulic
