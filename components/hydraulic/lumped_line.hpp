#pragma once
// hydraulic.LumpedLine: a transmission line as a chain of N segments of
// capacitance, inertance and resistance on a staggered grid (docs/transmission-lines.md;
// docs/transmission-lines.md).
#include <optional>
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
  static constexpr core::HydraulicPort kA{0, "a", "end at x = 0"};
  static constexpr core::HydraulicPort kB{1, "b", "end at x = L"};
  static inline const core::IntParam kN =
      core::Integer("N", "number of segments").Default(10.0).AtLeast(1).AtMost(5000);
  static inline const core::TextParam kForm =
      line::FormParam("end elements: PQ (inductive a, capacitive b), QP (mirror), PP (inductive ends, T-type), QQ "
                      "(capacitive ends, Pi-type)");
  static inline const core::TextParam kFriction =
      core::Text("friction", "laminar (Hagen-Poiseuille) or turbulent (Darcy: 64/Re, Blasius, blended)")
          .Default("laminar")
          .OneOf({"laminar", "turbulent"});
  static inline const core::TextParam kUnsteady =
      core::Text("unsteady", "frequency-dependent laminar friction: none or trikha (3 states per branch)")
          .Default("none")
          .OneOf({"none", "trikha"});
  static inline const core::Declaration kDeclaration{
      .type = "hydraulic.LumpedLine",
      .doc = "Transmission line as N lumped C-L-R segments on a staggered grid with half elements at the ends "
             "(docs/transmission-lines.md): form PQ/QP (one inductive, one capacitive end), PP (inductive ends), QQ (capacitive "
             "ends); laminar or turbulent friction, optional Trikha frequency-dependent friction. Eigenfrequency "
             "error -(omega T)^2/(24 N^2). An inductive end's flow is a state: connect it to a volume, a pressure "
             "source or a restriction, never to a flow source.",
      .ports = {kA, kB},
      .params = line::LineParams({kN, kForm, kFriction, kUnsteady}),
      .uses_fluid = true,
      .alternatives = line::LineAlternatives()};

  explicit LumpedLine(const core::Parameters& p);

  template <typename T>
  void Residual(const core::Locals<T>& x, core::Equations<T>& eq) const {
    for (const Node& nd : nodes_) {
      T net(0.0);  // flow into the node from the chain
      for (int b : nd.in) net += x.var(branches_[b].q);
      for (int b : nd.out) net -= x.var(branches_[b].q);
      if (nd.p.port) {
        eq.flow(*nd.p.port) = nd.C * nd.p.dot(x) - net;  // capacitive end: a volume at the port
      } else {
        eq.internal(nd.p.var) = (nd.C * nd.p.dot(x) - net) / qn_;
      }
    }
    for (const Branch& br : branches_) {
      const T& q = x.var(br.q);
      T friction = br.R * q;
      if (turbulent_) friction = friction * (line::FrictionFactorTimesRe(abs(q) * re_per_q_) / 64.0);
      for (size_t j = 0; j < br.w.size(); ++j) {
        const T& w = x.var(br.w[j]);
        friction += br.R * kTrikhaK[j] * (q - w);
        eq.internal(br.w[j]) = (x.var_dot(br.w[j]) * tau_[j] - q + w) / qn_;
      }
      eq.internal(br.q) = (br.I * x.var_dot(br.q) - br.left.value(x) + br.right.value(x) + friction) / kPref;
    }
    if (end_a_branch_ >= 0) eq.flow(kA) = x.var(branches_[end_a_branch_].q);
    if (end_b_branch_ >= 0) eq.flow(kB) = -x.var(branches_[end_b_branch_].q);
  }

  void Start(core::StartValues& s) const override;
  void DeclarePattern(core::Pattern& p) const override;
  void CheckTermination(int port, const core::Termination& t, std::string& error, std::string& warning) const override;

  const line::LineConstants& constants() const { return k_; }
  int segments() const { return n_; }

 private:
  static constexpr double kPref = 1e5;
  static constexpr int kUnsteadyTerms = 3;
  static constexpr double kTrikhaK[kUnsteadyTerms] = {20.0, 4.05, 0.5};  // m_j / 2
  static constexpr double kTrikhaN[kUnsteadyTerms] = {8000.0, 200.0, 26.4};

  /// A pressure point of the chain: a port (an end) or an inner node's variable.
  struct Point {
    std::optional<core::HydraulicPort> port;
    core::VarId var{-1};  // when not a port
    template <typename T>
    const T& value(const core::Locals<T>& x) const {
      return port ? x.p(*port) : x.var(var);
    }
    template <typename T>
    const T& dot(const core::Locals<T>& x) const {
      return port ? x.p_dot(*port) : x.var_dot(var);
    }
    core::Slot slot() const { return port ? core::Slot(*port) : core::Slot(var); }
  };
  struct Node {
    Point p;  // its pressure: a port (capacitive end) or an inner node
    double C;
    std::vector<int> in, out;  // branches flowing into / out of the node
  };
  struct Branch {
    Point left, right;           // the pressures at its ends (ports or nodes)
    core::VarId q;               // its flow (left -> right)
    std::vector<core::VarId> w;  // unsteady-friction states (Trikha), if any
    double I, R;
  };

  void BuildChain();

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
  double p0_, q0_;
  bool p0_given_;
};

}  // namespace hydromech::hydraulic
