#include "components/hydraulic/lumped_line.hpp"

#include <cmath>
#include <numbers>

#include "components/hydraulic/line_ends.hpp"

namespace hydromech::hydraulic {

LumpedLine::LumpedLine(const core::Parameters& p)
    : Component(p),
      k_(line::LineFromParameters(p)),
      form_(line::ParseForm(p, kForm)),
      n_(p.Get(kN)),
      turbulent_(p.Get(kFriction) == "turbulent"),
      unsteady_(p.Get(kUnsteady) == "trikha"),
      p0_(p.GetOr(line::kP0, 0.0)),
      q0_(p.Get(line::kQ0)),
      p0_given_(p.Given(line::kP0)) {
  qn_ = kPref / k_.Z0;
  re_per_q_ = 2.0 * k_.r / (k_.A * k_.nu);
  for (int j = 0; j < kUnsteadyTerms; ++j) tau_[j] = 1.0 / (kTrikhaN[j] * k_.wv);
  BuildChain();
}

void LumpedLine::BuildChain() {
  const bool cap_a = form_ == kQQ || form_ == kQP;
  const bool cap_b = form_ == kQQ || form_ == kPQ;
  const int inner = form_ == kPP ? n_ : n_ - 1;  // internal nodes
  const double Cs = k_.C / n_, Is = k_.I / n_, Rs = k_.R / n_;

  // Pressure points a, inner nodes, b, joined by inner + 1 branches; variables in chain order.
  std::vector<Point> points{Point{kA}};
  for (int m = 0; m <= inner; ++m) {
    const bool half = form_ == kPP && (m == 0 || m == inner);
    const std::string s = std::to_string(m + 1);
    Branch br{.left = points.back(),
              .q = AddVariable({"q_" + s, "m^3/s", "flow of branch " + s + " (towards b)", qn_}),
              .I = half ? 0.5 * Is : Is,
              .R = half ? 0.5 * Rs : Rs};
    for (int j = 0; j < kUnsteadyTerms && unsteady_; ++j) {
      br.w.push_back(AddVariable(
          {"w_" + s + "_" + std::to_string(j + 1), "m^3/s", "unsteady-friction state of branch " + s, qn_}));
    }
    points.push_back(m < inner ? Point{std::nullopt, AddVariable({"p_" + s, "Pa", "pressure of node " + s, kPref})}
                               : Point{kB});
    br.right = points.back();
    branches_.push_back(br);
  }
  const int last = static_cast<int>(points.size()) - 1;
  for (int i = 0; i <= last; ++i) {
    const bool port = i == 0 || i == last;
    if (port && !((i == 0 && cap_a) || (i == last && cap_b))) continue;
    Node nd{points[i], port ? 0.5 * Cs : Cs, {}, {}};
    if (i > 0) nd.in.push_back(i - 1);
    if (i < last) nd.out.push_back(i);
    nodes_.push_back(nd);
  }
  if (!cap_a) end_a_branch_ = 0;
  if (!cap_b) end_b_branch_ = last - 1;
}

void LumpedLine::Start(core::StartValues& s) const {
  // Steady flow q0 from a to b with p_a = p0; every variable at rest (y' = 0).
  const auto set = [&](core::VarId v, double value) {
    s.var(v) = value;
    s.var_dot(v) = 0.0;
  };
  const double re = std::abs(q0_) * re_per_q_;
  const double factor = turbulent_ ? line::FrictionFactorTimesRe(re) / 64.0 : 1.0;
  double p = p0_;
  for (const Branch& br : branches_) {
    set(br.q, q0_);
    for (core::VarId w : br.w) set(w, q0_);
    p -= br.R * factor * q0_;
    if (!br.right.port) {
      set(br.right.var, p);
    } else if (p0_given_) {
      s.p(*br.right.port) = p;
    }
  }
  if (p0_given_) s.p(kA) = p0_;
}

void LumpedLine::DeclarePattern(core::Pattern& p) const {
  for (const Node& nd : nodes_) {  // C p' = flow in - flow out
    p.Only(nd.p.slot(), {nd.p.slot()});
    for (int b : nd.in) p.Add(nd.p.slot(), branches_[b].q);
    for (int b : nd.out) p.Add(nd.p.slot(), branches_[b].q);
  }
  for (const Branch& br : branches_) {  // I q' = p_left - p_right - friction(q, w)
    p.Only(br.q, {br.q, br.left.slot(), br.right.slot()});
    for (core::VarId w : br.w) {
      p.Add(br.q, w);
      p.Only(w, {w, br.q});  // tau w' = q - w
    }
  }
  // An inductive end: the port's flow is its branch's flow.
  if (end_a_branch_ >= 0) p.Only(kA, {branches_[end_a_branch_].q});
  if (end_b_branch_ >= 0) p.Only(kB, {branches_[end_b_branch_].q});
}

void LumpedLine::CheckTermination(int port, const core::Termination& t, std::string& error,
                                  std::string& warning) const {
  const bool at_a = port == kA.index;
  const bool capacitive = at_a ? (form_ == kQQ || form_ == kQP) : (form_ == kQQ || form_ == kPQ);
  line::EndDescription end{this,
                           line::FormName(form_),
                           at_a ? "a" : "b",
                           capacitive ? line::EndKind::kCapacitive : line::EndKind::kFlowOutput,
                           !capacitive,
                           capacitive ? (at_a ? "PQ or PP" : "QP or PP") : (at_a ? "QP or QQ" : "PQ or QQ"),
                           k_.Z0,
                           (form_ == kPP || form_ == kQQ ? std::numbers::pi : 0.5 * std::numbers::pi) / k_.T};
  line::CheckLineEnd(end, t, error, warning);
}

}  // namespace hydromech::hydraulic
