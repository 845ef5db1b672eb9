#pragma once
// hydraulic.ModalLine: a hydraulic transmission line as N Galerkin modes
// (docs/transmission-lines.md).
#include <optional>
#include <string>
#include <vector>

#include "components/hydraulic/line_math.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Modal transmission line of length L and inner radius r; port a at x = 0, b at x = L,
/// q into the line at each port; P1 = p_a, Q1 = q_a, P2 = p_b, Q2 = -q_b.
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
  static constexpr core::HydraulicPort kA{0, "a", "end at x = 0"};
  static constexpr core::HydraulicPort kB{1, "b", "end at x = L"};
  static inline const core::IntParam kN = core::Integer("N", "number of modes").Default(8.0).AtLeast(1).AtMost(1000);
  static inline const core::TextParam kForm = line::FormParam(
      "causality: PQ (pressure-input a, flow-input b), QP (mirror), PP (both pressure-input), QQ (both flow-input)");
  static inline const core::TextParam kFriction =
      core::Text("friction",
                 "lossless, linear (Poiseuille) or dissipative (exact Bessel poles per mode); all laminar: no "
                 "turbulent friction (docs/transmission-lines.md)")
          .Default("dissipative")
          .OneOf({"lossless", "linear", "dissipative"});
  static inline const core::IntParam kStaticCorrection =
      core::Integer("static_correction", "1: passive static feedthrough making the DC gains exact (1.5.3); 0: off")
          .Default(1.0)
          .AtLeast(0)
          .AtMost(1);
  static inline const core::IntParam kEndCompliance =
      core::Integer("end_compliance",
                    "1: add the truncated residual compliance at the pressure-input ends (PQ/QP: (1 - h_N) C; PP: "
                    "C (1/3 - cY_N) at each end); 0: off")
          .Default(0.0)
          .AtLeast(0)
          .AtMost(1);
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.ModalLine",
      .doc = "Transmission line as N Galerkin modes (docs/transmission-lines.md): exact for N -> inf, "
             "passive for any N. form PQ/QP (mixed: pressure-input end / flow-input end), PP (both pressure-input), "
             "QQ (both flow-input); friction lossless, linear or dissipative (per-mode R-L element matched to the "
             "exact Bessel pole); static correction for exact DC gains. A pressure-input end's flow is an output "
             "without feedthrough: connect it to a volume, a pressure source or a restriction, never to a flow "
             "source.",
      .ports = {kA, kB},
      .params = line::LineParams({kN, kForm, kFriction, kStaticCorrection, kEndCompliance}),
      .uses_fluid = true,
      .alternatives = line::LineAlternatives()};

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

  void Start(core::StartValues& s) const override;
  void DeclarePattern(core::Pattern& p) const override;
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
  /// The states of mode k: its pressure and flow amplitudes and, with dissipative
  /// friction, the flow through the R-L element's inductance.
  struct ModeVars {
    core::VarId pi, theta;
    std::optional<core::VarId> w;
  };

  static constexpr double kPref = 1e5;  // pressure scale of the equations [Pa]

  void AddEndVariables(double qn);
  void DeclareMixedPattern(core::Pattern& p) const;
  void DeclareAdmittancePattern(core::Pattern& p) const;
  void DeclareImpedancePattern(core::Pattern& p) const;
  // The ends of the mixed forms: PQ pressure-input a, flow-input b; QP the mirror.
  core::HydraulicPort PressureInputEnd() const { return form_ == kPQ ? kA : kB; }
  core::HydraulicPort FlowInputEnd() const { return form_ == kPQ ? kB : kA; }

  template <typename T>
  T FrictionState(const core::Locals<T>& x, const ModeVars& m) const {
    return m.w ? x.var(*m.w) : T(0.0);
  }
  template <typename T>
  T ModeFriction(const T& theta, const T& w, int k) const {
    return k_.R * theta + (has_w_ ? rp_[k - 1] * (theta - w) : T(0.0));
  }
  /// The R-L element of mode k: w_k' = a_k (theta_k - w_k), scaled.
  template <typename T>
  void FrictionEquation(const core::Locals<T>& x, core::Equations<T>& eq, const ModeVars& m, const T& th, const T& w,
                        int k) const {
    if (m.w) eq.internal(*m.w) = (x.var_dot(*m.w) / ra_[k - 1] - th + w) * (k_.Z0 / kPref);
  }

  template <typename T>
  void Mixed(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const core::HydraulicPort pin = PressureInputEnd(), pout = FlowInputEnd();
    const T& p1 = x.p(pin);
    const T& p2 = x.p(pout);
    const T q2 = sgn_ * x.var(end_flow_);  // flow out of the (possibly mirrored) line at its flow-input end
    T sum_theta(0.0), sum_pi(0.0);
    for (int k = 1; k <= n_; ++k) {
      const ModeVars& m = modes_[k - 1];
      const T& pi = x.var(m.pi);
      const T& th = x.var(m.theta);
      const T w = FrictionState(x, m);
      const double lam = lam_[k - 1], sigma = (k % 2 == 1) ? 1.0 : -1.0;
      eq.internal(m.pi) = (k_.T * x.var_dot(m.pi) - lam * k_.Z0 * th + 2.0 * sigma * k_.Z0 * q2) / kPref;
      eq.internal(m.theta) = (k_.I * x.var_dot(m.theta) - 2.0 * p1 + lam * pi + ModeFriction(th, w, k)) / kPref;
      FrictionEquation(x, eq, m, th, w, k);
      sum_theta += th;
      sum_pi += sigma * pi;
    }
    eq.flow(pin) = sum_theta + cg_ * q2 + (cres_ > 0.0 ? cres_ * x.p_dot(pin) : T(0.0));
    eq.flow(pout) = -q2;
    eq.internal(end_flow_) = (p2 - sum_pi - cg_ * p1 + ch_ * k_.R * q2) / kPref;
  }

  template <typename T>
  void Admittance(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& p1 = x.p(kA);
    const T& p2 = x.p(kB);
    const T& th0 = x.var(theta0_);
    const T w0 = w0_ ? x.var(*w0_) : T(0.0);
    eq.internal(theta0_) =
        (k_.I * x.var_dot(theta0_) - (p1 - p2) + k_.R * th0 + (has_w_ ? rp0_ * (th0 - w0) : T(0.0))) / kPref;
    if (w0_) eq.internal(*w0_) = (x.var_dot(*w0_) / ra0_ - th0 + w0) * (k_.Z0 / kPref);
    T q1 = th0, q2 = th0;
    for (int k = 1; k <= n_; ++k) {
      const ModeVars& m = modes_[k - 1];
      const T& pi = x.var(m.pi);
      const T& th = x.var(m.theta);
      const T w = FrictionState(x, m);
      const double mu = lam_[k - 1], sk = (k % 2 == 0) ? 1.0 : -1.0;  // (-1)^k
      eq.internal(m.pi) = (k_.T * x.var_dot(m.pi) - mu * k_.Z0 * th) / kPref;
      eq.internal(m.theta) =
          (k_.I * x.var_dot(m.theta) - 2.0 * (p1 - sk * p2) + mu * pi + ModeFriction(th, w, k)) / kPref;
      FrictionEquation(x, eq, m, th, w, k);
      q1 += th;
      q2 += sk * th;
    }
    eq.flow(kA) = q1 + (cres_ > 0.0 ? cres_ * x.p_dot(kA) : T(0.0));
    eq.flow(kB) = -q2 + (cres_ > 0.0 ? cres_ * x.p_dot(kB) : T(0.0));
  }

  template <typename T>
  void Impedance(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const T& q1 = x.var(q1_);
    const T& q2 = x.var(q2_);
    const T& pi0 = x.var(pi0_);
    eq.internal(pi0_) = (k_.T * x.var_dot(pi0_) - k_.Z0 * (q1 - q2)) / kPref;
    T p1 = pi0, p2 = pi0;
    for (int k = 1; k <= n_; ++k) {
      const ModeVars& m = modes_[k - 1];
      const T& pi = x.var(m.pi);
      const T& th = x.var(m.theta);
      const T w = FrictionState(x, m);
      const double mu = lam_[k - 1], sk = (k % 2 == 0) ? 1.0 : -1.0;
      eq.internal(m.pi) = (k_.T * x.var_dot(m.pi) - 2.0 * k_.Z0 * (q1 - sk * q2) + mu * k_.Z0 * th) / kPref;
      eq.internal(m.theta) = (k_.I * x.var_dot(m.theta) - mu * pi + ModeFriction(th, w, k)) / kPref;
      FrictionEquation(x, eq, m, th, w, k);
      p1 += pi;
      p2 += sk * pi;
    }
    eq.flow(kA) = q1;
    eq.flow(kB) = -q2;
    eq.internal(q1_) = (x.p(kA) - p1 - rc_ * q1) / kPref;
    eq.internal(q2_) = (x.p(kB) - p2 + rc_ * q2) / kPref;
  }

  line::LineConstants k_;
  Form form_;
  line::Friction friction_;
  int n_;
  bool has_w_;
  // The internal variables (AddVariable), by form.
  core::VarId end_flow_{-1};               // PQ, QP: Q2 (PQ) or Q1 = -Q2 of the mirrored line (QP)
  core::VarId theta0_{-1};                 // PP: rigid-column mode 0
  std::optional<core::VarId> w0_;          // PP: its friction state (dissipative)
  core::VarId q1_{-1}, q2_{-1}, pi0_{-1};  // QQ: the end flows and capacitance mode 0
  std::vector<ModeVars> modes_;            // modes 1..N (index k-1)
  std::vector<double> lam_, rp_, ra_;
  double rp0_ = 0.0, ra0_ = 1.0;  // PP mode 0 friction
  double cg_ = 0.0, ch_ = 0.0, rc_ = 0.0;
  double cres_ = 0.0;  // residual end compliance [m^3/Pa] (end_compliance = 1)
  double sgn_ = 1.0;   // end_flow_ of the mixed forms: Q2 (PQ) or Q1 = -Q2 (QP)
  double p0_, q0_;
  bool p0_given_;
};

}  // namespace hydromech::hydraulic
