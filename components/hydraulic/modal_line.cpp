#include "components/hydraulic/modal_line.hpp"

#include <cmath>
#include <numbers>

#include "components/hydraulic/line_ends.hpp"

namespace hydromech::hydraulic {

namespace {

constexpr double kPi = std::numbers::pi;

double Sk(int k) { return k % 2 == 0 ? 1.0 : -1.0; }     // (-1)^k
double Sigma(int k) { return k % 2 == 1 ? 1.0 : -1.0; }  // (-1)^(k+1)

}  // namespace

ModalLine::ModalLine(const core::Parameters& p)
    : Component(p),
      k_(line::LineFromParameters(p)),
      form_(line::ParseForm(p, kForm)),
      friction_(line::ParseFriction(p, kFriction)),
      n_(p.Get(kN)),
      p0_(p.GetOr(line::kP0, 0.0)),
      q0_(p.Get(line::kQ0)),
      p0_given_(p.Given(line::kP0)) {
  const bool correction = p.Get(kStaticCorrection) == 1;
  const bool compliance = p.Get(kEndCompliance) == 1;
  has_w_ = friction_ == line::Friction::kDissipative;
  if (friction_ == line::Friction::kLossless) k_.R = 0.0;  // R enters the modes only through the friction model
  const bool mixed = form_ == kPQ || form_ == kQP;

  // Internal variables, then the modes.
  const double qn = kPref / k_.Z0;  // flow scale matching the pressure scale
  AddEndVariables(qn);
  for (int k = 1; k <= n_; ++k) {
    const std::string s = std::to_string(k);
    ModeVars m{AddVariable({"pi_" + s, "Pa", "pressure amplitude of mode " + s, kPref}),
               AddVariable({"theta_" + s, "m^3/s", "flow amplitude of mode " + s, qn}), std::nullopt};
    if (has_w_) m.w = AddVariable({"w_" + s, "m^3/s", "friction state of mode " + s + " (flow through L_p)", qn});
    modes_.push_back(m);
    lam_.push_back(mixed ? (k - 0.5) * kPi : k * kPi);
    if (has_w_) {
      const line::RLMatch match = line::MatchRL(lam_.back() / k_.Dn);
      rp_.push_back(match.rho * k_.R);
      ra_.push_back(match.a_bar * k_.wv);
    } else {
      rp_.push_back(0.0);
      ra_.push_back(1.0);
    }
  }
  if (has_w_) {
    rp0_ = 2.0 * k_.R;  // low-frequency Pade match for the rigid column (1.7.3)
    ra0_ = 48.0 * k_.wv;
  }
  if (correction) {
    cg_ = 1.0 - line::SumG(n_);
    ch_ = 1.0 - line::SumH(n_);
    rc_ = 0.5 * k_.R * (1.0 - line::SumHZ(n_));
  }
  if (compliance) {
    if (mixed) cres_ = (1.0 - line::SumH(n_)) * k_.C;
    if (form_ == kPP) cres_ = (1.0 / 3.0 - line::SumCY(n_)) * k_.C;
    if (form_ == kQQ) p.Fail(kEndCompliance, "the QQ form has the exact capacitance already (mode 0)");
  }
  sgn_ = form_ == kQP ? -1.0 : 1.0;
}

void ModalLine::AddEndVariables(double qn) {
  switch (form_) {
    case kPQ: end_flow_ = AddVariable({"Q2", "m^3/s", "flow leaving the line at b (= -b.q)", qn}); break;
    case kQP: end_flow_ = AddVariable({"Q1", "m^3/s", "flow entering the line at a (= a.q)", qn}); break;
    case kPP:
      theta0_ = AddVariable({"theta_0", "m^3/s", "mean flow (rigid-column mode 0)", qn});
      if (has_w_) w0_ = AddVariable({"w_0", "m^3/s", "friction state of mode 0", qn});
      break;
    case kQQ:
      q1_ = AddVariable({"Q1", "m^3/s", "flow entering the line at a (= a.q)", qn});
      q2_ = AddVariable({"Q2", "m^3/s", "flow leaving the line at b (= -b.q)", qn});
      pi0_ = AddVariable({"pi_0", "Pa", "mean pressure (capacitance mode 0)", kPref});
      break;
  }
}

void ModalLine::Start(core::StartValues& s) const {
  // Steady flow q0 from a to b with p_a = p0 (1.7.4); at rest for q0 = 0. Every variable at rest (y' = 0).
  const auto set = [&](core::VarId v, double value) {
    s.var(v) = value;
    s.var_dot(v) = 0.0;
  };
  const double R = k_.R;
  double pa = p0_;
  double pb = pa - R * q0_;
  switch (form_) {
    case kPQ:
    case kQP: {
      // Line as seen from its pressure-input end: P1 there, Q0 towards the flow-input end.
      const double P1 = form_ == kPQ ? pa : pb;
      const double Q0 = form_ == kPQ ? q0_ : -q0_;
      double sum_pi = 0.0;
      for (int k = 1; k <= n_; ++k) {
        const ModeVars& m = modes_[k - 1];
        const double lam = lam_[k - 1];
        const double theta = 2.0 * Sigma(k) * Q0 / lam;
        const double pi = 2.0 * P1 / lam - 2.0 * Sigma(k) * R * Q0 / (lam * lam);
        set(m.theta, theta);
        if (m.w) set(*m.w, theta);
        set(m.pi, pi);
        sum_pi += Sigma(k) * pi;
      }
      set(end_flow_, sgn_ * Q0);
      const double P2 = sum_pi + cg_ * P1 - ch_ * R * Q0;  // = P1 - R Q0 with the static correction
      (form_ == kPQ ? pb : pa) = P2;
      break;
    }
    case kPP:
      set(theta0_, q0_);
      if (w0_) set(*w0_, q0_);
      for (int k = 1; k <= n_; ++k) {
        const ModeVars& m = modes_[k - 1];
        set(m.pi, 2.0 * (pa - Sk(k) * pb) / lam_[k - 1]);
        set(m.theta, 0.0);
        if (m.w) set(*m.w, 0.0);
      }
      break;
    case kQQ: {
      double sum = 0.0, alt = 0.0;
      for (int k = 1; k <= n_; ++k) {
        const ModeVars& m = modes_[k - 1];
        const double mu = lam_[k - 1];
        const double theta = 2.0 * (1.0 - Sk(k)) * q0_ / mu;
        const double pi = R * theta / mu;
        set(m.theta, theta);
        if (m.w) set(*m.w, theta);
        set(m.pi, pi);
        sum += pi;
        alt += Sk(k) * pi;
      }
      const double pi0 = pa - sum - rc_ * q0_;
      set(q1_, q0_);
      set(q2_, q0_);
      set(pi0_, pi0);
      pb = pi0 + alt - rc_ * q0_;
      break;
    }
  }
  if (p0_given_) {
    s.p(kA) = pa;
    s.p(kB) = pb;
  }
}

void ModalLine::DeclarePattern(core::Pattern& p) const {
  switch (form_) {
    case kPQ:
    case kQP: DeclareMixedPattern(p); break;
    case kPP: DeclareAdmittancePattern(p); break;
    case kQQ: DeclareImpedancePattern(p); break;
  }
  // Added to the mode rows the form narrowed: C pi_k' = lambda_k theta_k + (the ends), I theta_k' =
  // -lambda_k pi_k - R theta_k - R_p,k (theta_k - w_k) + (the ends), w_k' = a_k (theta_k - w_k).
  for (const ModeVars& m : modes_) {
    p.Add(m.pi, m.pi);
    p.Add(m.pi, m.theta);
    p.Add(m.theta, m.pi);
    p.Add(m.theta, m.theta);
    if (!m.w) continue;
    p.Add(m.theta, *m.w);
    p.Only(*m.w, {m.theta, *m.w});
  }
}

void ModalLine::DeclareMixedPattern(core::Pattern& p) const {
  const core::HydraulicPort pin = PressureInputEnd(), pout = FlowInputEnd();
  p.Only(pin, {end_flow_});  // Q1 = sum theta_k + (1 - g_N) Q2 [+ C_res P1']
  if (cres_ > 0.0) p.Add(pin, pin);
  p.Only(pout, {end_flow_});
  p.Only(end_flow_, {pin, pout, end_flow_});  // P2 = sum sigma_k pi_k + (1 - g_N) P1 - (1 - h_N) R Q2
  for (const ModeVars& m : modes_) {
    p.Add(pin, m.theta);
    p.Add(end_flow_, m.pi);
    p.Only(m.pi, {end_flow_});
    p.Only(m.theta, {pin});
  }
  // The (1 - g_N) Q2 feedthrough into the pressure-input end's flow (1.8.1): formally it
  // makes "flow source at the pressure-input end" solvable, with gain 1/(1 - g_N).
  p.Weak(pin, end_flow_);
}

void ModalLine::DeclareAdmittancePattern(core::Pattern& p) const {
  for (core::HydraulicPort end : {kA, kB}) {
    p.Only(end, {theta0_});  // the end flows: theta_0 and every theta_k [+ the residual compliance]
    if (cres_ > 0.0) p.Add(end, end);
  }
  p.Only(theta0_, {theta0_, kA, kB});
  if (w0_) {
    p.Add(theta0_, *w0_);
    p.Only(*w0_, {theta0_, *w0_});
  }
  for (const ModeVars& m : modes_) {
    for (core::HydraulicPort end : {kA, kB}) p.Add(end, m.theta);
    p.None(m.pi);
    p.Only(m.theta, {kA, kB});
  }
}

void ModalLine::DeclareImpedancePattern(core::Pattern& p) const {
  p.Only(kA, {q1_});
  p.Only(kB, {q2_});
  p.Only(q1_, {kA, pi0_, q1_});  // P1 = pi_0 + sum pi_k + R_c Q1
  p.Only(q2_, {kB, pi0_, q2_});
  p.Only(pi0_, {pi0_, q1_, q2_});
  for (const ModeVars& m : modes_) {
    p.Add(q1_, m.pi);
    p.Add(q2_, m.pi);
    p.Only(m.pi, {q1_, q2_});
    p.None(m.theta);
  }
}

void ModalLine::CheckTermination(int port, const core::Termination& t, std::string& error,
                                 std::string& warning) const {
  const bool at_a = port == kA.index;
  line::EndDescription end{this, line::FormName(form_), at_a ? "a" : "b", line::EndKind::kFlowOutput, true, "", k_.Z0,
                           0.0};
  const bool mixed = form_ == kPQ || form_ == kQP;
  end.w1 = (mixed ? 0.5 * kPi : kPi) / k_.T;
  const bool pressure_input = form_ == kPP || (form_ == kPQ && at_a) || (form_ == kQP && !at_a);
  end.pressure_input = pressure_input;
  if (pressure_input) {
    end.kind = cres_ > 0.0 ? line::EndKind::kCapacitive : line::EndKind::kFlowOutput;
    end.other_forms = at_a ? "QP or QQ" : "PQ or QQ";
  } else {
    const double feedthrough = form_ == kQQ ? rc_ : ch_ * k_.R;
    end.kind = feedthrough > 0.0 ? line::EndKind::kPressureFeedthrough : line::EndKind::kPressureStiff;
    end.other_forms = at_a ? "PQ or PP" : "QP or PP";
  }
  line::CheckLineEnd(end, t, error, warning);
}

}  // namespace hydromech::hydraulic
