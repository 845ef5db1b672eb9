#pragma once
// hydraulic.LumpedLine: a transmission line as a chain of N segments of
// capacitance, inertance and resistance on a staggered grid (spec 1.9.4;
// docs/transmission-lines.md).
#include <string>
#include <vector>

#include "components/hydraulic/line_math.hpp"
#include "core/component.hpp"

namespace hydromech::hydraulic {

/// Lumped line of length L in N segments: C_s = C/N, I_s = I/N, R_s = R/N (1.9.4).
///   node j:    C_j dp_j/dt = (flow in) - (flow out)
///   branch m:  I_m dq_m/dt = p_left - p_right - R_m(q_m) q_m [- R_m sum_j K_j (q_m - w_mj)]
/// Half elements at the ends (staggered grid) by the form:
///   PP (T-type, inductive ends):  branches I/(2N) at both ends, N nodes C/N;
///   QQ (Pi-type, capacitive ends): end nodes C/(2N) at the ports, N branches;
///   PQ (a inductive, b capacitive): N branches from a, nodes C/N, the last (port b) C/(2N);
///   QP: the mirror image.
/// An inductive end is a pressure-input end (its flow is a state: never feed it from a flow
/// source or a blocked end); a capacitive end behaves as a volume at the port.
/// Friction: laminar (Hagen-Poiseuille), or turbulent (Darcy f_D(Re): 64/Re, Blasius above
/// Re = 4000, cubic blend between 2000 and 4000); optional frequency-dependent (unsteady)
/// laminar friction with Trikha's three states per branch, tau_j dw_j/dt = q - w_j,
/// tau_j = 1/(n_j omega_v), K_j = m_j/2, m = (40, 8.1, 1), n = (8000, 200, 26.4).
class LumpedLine final : public core::Component<LumpedLine> {
 public:
  using Form = line::Form;
  static constexpr Form kPP = Form::kPP, kQQ = Form::kQQ, kPQ = Form::kPQ, kQP = Form::kQP;
  enum { kA, kB };
  static const core::Declaration kDeclaration;

  explicit LumpedLine(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    const int np = num_ports();
    // Value and derivative of a local slot: a port's across variable or an internal variable.
    const auto val = [&](int slot) -> const T& { return slot < np ? x.across(slot) : x.var(slot - np); };
    const auto dot = [&](int slot) -> const T& { return slot < np ? x.across_dot(slot) : x.var_dot(slot - np); };
    for (const Node& nd : nodes_) {
      T net(0.0);  // flow into the node from the chain
      for (int b : nd.in) net += val(branches_[b].q);
      for (int b : nd.out) net -= val(branches_[b].q);
      if (nd.slot < np) {
        eq.through(nd.slot) = nd.C * dot(nd.slot) - net;  // capacitive end: a volume at the port
      } else {
        eq.internal(nd.slot - np) = (nd.C * dot(nd.slot) - net) / qn_;
      }
    }
    for (const Branch& br : branches_) {
      const T& q = val(br.q);
      T friction = br.R * q;
      if (turbulent_) friction = friction * (line::FrictionFactorTimesRe(abs(q) * re_per_q_) / 64.0);
      if (unsteady_) {
        for (int j = 0; j < kUnsteadyTerms; ++j) {
          const T& w = val(br.w0 + j);
          friction += br.R * kTrikhaK[j] * (q - w);
          eq.internal(br.w0 + j - np) = (dot(br.w0 + j) * tau_[j] - q + w) / qn_;
        }
      }
      eq.internal(br.q - np) = (br.I * dot(br.q) - val(br.left) + val(br.right) + friction) / kPref;
    }
    if (end_a_branch_ >= 0) eq.through(kA) = val(branches_[end_a_branch_].q);
    if (end_b_branch_ >= 0) eq.through(kB) = -val(branches_[end_b_branch_].q);
  }

  void Start(double* y, double* yp) const override;
  bool MayDepend(int r, int c) const override;
  void CheckTermination(int port, const core::Termination& t, std::string& error, std::string& warning) const override;

  const line::LineConstants& constants() const { return k_; }
  int segments() const { return n_; }

 private:
  static constexpr double kPref = 1e5;
  static constexpr int kUnsteadyTerms = 3;
  static constexpr double kTrikhaK[kUnsteadyTerms] = {20.0, 4.05, 0.5};  // m_j / 2
  static constexpr double kTrikhaN[kUnsteadyTerms] = {8000.0, 200.0, 26.4};

  struct Node {
    int slot;  // local slot of its pressure: a port (capacitive end) or an internal variable
    double C;
    std::vector<int> in, out;  // branches flowing into / out of the node
  };
  struct Branch {
    int left, right;  // local slots of the pressures at its ends (ports or nodes)
    int q;            // local slot of its flow (left -> right)
    int w0;           // first unsteady-friction state (if any)
    double I, R;
  };

  line::LineConstants k_;
  Form form_;
  int n_;
  bool turbulent_, unsteady_;
  double qn_;        // flow scale
  double re_per_q_;  // Re / |q| = d / (A nu)
  double tau_[kUnsteadyTerms] = {0.0, 0.0, 0.0};
  std::vector<Node> nodes_;
  std::vector<Branch> branches_;
  int end_a_branch_ = -1, end_b_branch_ = -1;  // inductive ends: the branch at the port
  std::vector<std::vector<int>> deps_;         // local pattern, sorted per row
  double p0_, q0_;
  bool p0_given_;
};

}  // namespace hydromech::hydraulic
