#include "components/hydraulic/lumped_line.hpp"

#include <algorithm>
#include <numbers>

#include "components/hydraulic/line_ends.hpp"

namespace hydromech::hydraulic {

namespace {

std::vector<core::ParamDecl> LumpedParams() {
  std::vector<core::ParamDecl> p = line::CommonLineParams();
  p.push_back({"N", "1", "number of segments", 10.0, 1.0, 5000.0});
  p.push_back(line::FormParam(
      "end elements: PQ (inductive a, capacitive b), QP (mirror), PP (inductive ends, T-type), QQ (capacitive ends, "
      "Pi-type)"));
  p.push_back({"friction", "", "laminar (Hagen-Poiseuille) or turbulent (Darcy: 64/Re, Blasius, blended)",
               core::kRequired, -core::kInf, core::kInf, core::ParamKind::kText, "laminar"});
  p.push_back({"unsteady", "", "frequency-dependent laminar friction: none or trikha (3 states per branch)",
               core::kRequired, -core::kInf, core::kInf, core::ParamKind::kText, "none"});
  return p;
}

bool Choice(const core::Parameters& p, const std::string& name, const char* off, const char* on) {
  const std::string& s = p.Text(name);
  if (s == off) return false;
  if (s == on) return true;
  p.Fail(name, std::string("expected ") + off + " or " + on + ", got \"" + s + "\"");
}

}  // namespace

const core::Declaration LumpedLine::kDeclaration{
    .type = "hydraulic.LumpedLine",
    .doc = "Transmission line as N lumped C-L-R segments on a staggered grid with half elements at the ends (spec "
           "1.9.4): form PQ/QP (one inductive, one capacitive end), PP (inductive ends), QQ (capacitive ends); "
           "laminar or turbulent friction, optional Trikha frequency-dependent friction. Eigenfrequency error "
           "-(omega T)^2/(24 N^2). An inductive end's flow is a state: connect it to a volume, a pressure source "
           "or a restriction, never to a flow source.",
    .ports = {{"a", core::Domain::kHydraulic, "end at x = 0"}, {"b", core::Domain::kHydraulic, "end at x = L"}},
    .params = LumpedParams(),
    .uses_fluid = true};

LumpedLine::LumpedLine(const core::Parameters& p)
    : Component(p),
      k_(line::LineFromParameters(p)),
      form_(line::ParseForm(p, "form")),
      n_(p.Integer("N")),
      turbulent_(Choice(p, "friction", "laminar", "turbulent")),
      unsteady_(Choice(p, "unsteady", "none", "trikha")),
      p0_(p.Given("p0") ? p.Real("p0") : 0.0),
      q0_(p.Real("q0")),
      p0_given_(p.Given("p0")) {
  qn_ = kPref / k_.Z0;
  re_per_q_ = 2.0 * k_.r / (k_.A * k_.nu);
  for (int j = 0; j < kUnsteadyTerms; ++j) tau_[j] = 1.0 / (kTrikhaN[j] * k_.wv);
  const bool cap_a = form_ == kQQ || form_ == kQP;
  const bool cap_b = form_ == kQQ || form_ == kPQ;
  const int inner = form_ == kPP ? n_ : n_ - 1;  // internal nodes
  const double Cs = k_.C / n_, Is = k_.I / n_, Rs = k_.R / n_;

  // Pressure points a, inner nodes, b, joined by inner + 1 branches; variables in chain order.
  std::vector<int> point_slot{kA};
  for (int m = 0; m <= inner; ++m) {
    Branch br{};
    br.left = point_slot.back();
    const bool half = form_ == kPP && (m == 0 || m == inner);
    br.I = half ? 0.5 * Is : Is;
    br.R = half ? 0.5 * Rs : Rs;
    br.q = num_locals();
    const std::string s = std::to_string(m + 1);
    AddVariable({"q_" + s, "m^3/s", "flow of branch " + s + " (towards b)", qn_});
    if (unsteady_) {
      br.w0 = num_locals();
      for (int j = 0; j < kUnsteadyTerms; ++j) {
        AddVariable({"w_" + s + "_" + std::to_string(j + 1), "m^3/s", "unsteady-friction state of branch " + s, qn_});
      }
    }
    if (m < inner) {
      point_slot.push_back(num_locals());
      AddVariable({"p_" + s, "Pa", "pressure of node " + s, kPref});
    } else {
      point_slot.push_back(kB);
    }
    br.right = point_slot.back();
    branches_.push_back(br);
  }
  const int last = static_cast<int>(point_slot.size()) - 1;
  for (int i = 0; i <= last; ++i) {
    const bool port = i == 0 || i == last;
    if (port && !((i == 0 && cap_a) || (i == last && cap_b))) continue;
    Node nd{point_slot[i], port ? 0.5 * Cs : Cs, {}, {}};
    if (i > 0) nd.in.push_back(i - 1);
    if (i < last) nd.out.push_back(i);
    nodes_.push_back(nd);
  }
  if (!cap_a) end_a_branch_ = 0;
  if (!cap_b) end_b_branch_ = last - 1;

  // Local pattern.
  deps_.assign(num_locals(), {});
  for (const Node& nd : nodes_) {
    deps_[nd.slot].push_back(nd.slot);
    for (int b : nd.in) deps_[nd.slot].push_back(branches_[b].q);
    for (int b : nd.out) deps_[nd.slot].push_back(branches_[b].q);
  }
  for (const Branch& br : branches_) {
    auto& d = deps_[br.q];
    d.insert(d.end(), {br.q, br.left, br.right});
    for (int j = 0; j < kUnsteadyTerms && unsteady_; ++j) {
      d.push_back(br.w0 + j);
      deps_[br.w0 + j] = {br.w0 + j, br.q};
    }
  }
  if (end_a_branch_ >= 0) deps_[kA].push_back(branches_[end_a_branch_].q);
  if (end_b_branch_ >= 0) deps_[kB].push_back(branches_[end_b_branch_].q);
  for (auto& d : deps_) {
    std::sort(d.begin(), d.end());
    d.erase(std::unique(d.begin(), d.end()), d.end());
  }
}

void LumpedLine::Start(double* y, double* yp) const {
  // Steady flow q0 from a to b with p_a = p0.
  const double re = std::abs(q0_) * re_per_q_;
  const double factor = turbulent_ ? line::FrictionFactorTimesRe(re) / 64.0 : 1.0;
  double p = p0_;
  for (const Branch& br : branches_) {
    y[br.q] = q0_;
    for (int j = 0; j < kUnsteadyTerms && unsteady_; ++j) y[br.w0 + j] = q0_;
    p -= br.R * factor * q0_;
    if (br.right >= num_ports() || p0_given_) y[br.right] = p;
  }
  if (p0_given_) y[kA] = p0_;
  for (int i = 0; i < num_locals(); ++i) yp[i] = 0.0;
}

bool LumpedLine::MayDepend(int r, int c) const { return std::binary_search(deps_[r].begin(), deps_[r].end(), c); }

void LumpedLine::CheckTermination(int port, const core::Termination& t, std::string& error,
                                  std::string& warning) const {
  const bool capacitive = port == kA ? (form_ == kQQ || form_ == kQP) : (form_ == kQQ || form_ == kPQ);
  line::EndDescription end{this,
                           line::FormName(form_),
                           port == kA ? "a" : "b",
                           capacitive ? line::EndKind::kCapacitive : line::EndKind::kFlowOutput,
                           !capacitive,
                           capacitive ? (port == kA ? "PQ or PP" : "QP or PP") : (port == kA ? "QP or QQ" : "PQ or QQ"),
                           k_.Z0,
                           (form_ == kPP || form_ == kQQ ? std::numbers::pi : 0.5 * std::numbers::pi) / k_.T};
  line::CheckLineEnd(end, t, error, warning);
}

}  // namespace hydromech::hydraulic
