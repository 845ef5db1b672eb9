#include "components/hydraulic/modal_line.hpp"

#include <cmath>
#include <numbers>

#include "components/hydraulic/line_ends.hpp"

namespace hydromech::hydraulic {

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<core::ParamDecl> ModalParams() {
  std::vector<core::ParamDecl> p = line::CommonLineParams();
  p.push_back({"N", "1", "number of modes", 8.0, 1.0, 1000.0});
  p.push_back(line::FormParam(
      "causality: PQ (pressure-input a, flow-input b), QP (mirror), PP (both pressure-input), QQ (both flow-input)"));
  p.push_back({"friction", "", "lossless, linear (Poiseuille) or dissipative (exact Bessel poles per mode)",
               core::kRequired, -core::kInf, core::kInf, core::ParamKind::kText, "dissipative"});
  p.push_back({"static_correction", "1", "1: passive static feedthrough making the DC gains exact (1.5.3); 0: off",
               1.0, 0.0, 1.0});
  p.push_back({"end_compliance", "1",
               "1: add the truncated residual compliance at the pressure-input ends (PQ/QP: (1 - h_N) C; PP: "
               "C (1/3 - cY_N) at each end); 0: off",
               0.0, 0.0, 1.0});
  return p;
}

bool Flag(const core::Parameters& p, const std::string& name) {
  const double v = p.Real(name);
  if (v != 0.0 && v != 1.0) p.Fail(name, "expected 0 or 1");
  return v == 1.0;
}

double Sk(int k) { return k % 2 == 0 ? 1.0 : -1.0; }     // (-1)^k
double Sigma(int k) { return k % 2 == 1 ? 1.0 : -1.0; }  // (-1)^(k+1)

}  // namespace

const core::Declaration ModalLine::kDeclaration{
    .type = "hydraulic.ModalLine",
    .doc = "Transmission line as N Galerkin modes (spec transmission-lines.md 1.5-1.8): exact for N -> inf, passive "
           "for any N. form PQ/QP (mixed: pressure-input end / flow-input end), PP (both pressure-input), QQ (both "
           "flow-input); friction lossless, linear or dissipative (per-mode R-L element matched to the exact Bessel "
           "pole); static correction for exact DC gains. A pressure-input end's flow is an output without "
           "feedthrough: connect it to a volume, a pressure source or a restriction, never to a flow source.",
    .ports = {{"a", core::Domain::kHydraulic, "end at x = 0"}, {"b", core::Domain::kHydraulic, "end at x = L"}},
    .params = ModalParams(),
    .uses_fluid = true};

ModalLine::ModalLine(const core::Parameters& p)
    : Component(p),
      k_(line::LineFromParameters(p)),
      form_(line::ParseForm(p, "form")),
      friction_(line::ParseFriction(p, "friction")),
      n_(p.Integer("N")),
      p0_(p.Given("p0") ? p.Real("p0") : 0.0),
      q0_(p.Real("q0")),
      p0_given_(p.Given("p0")) {
  const bool correction = Flag(p, "static_correction");
  const bool compliance = Flag(p, "end_compliance");
  has_w_ = friction_ == line::Friction::kDissipative;
  per_mode_ = has_w_ ? 3 : 2;
  if (friction_ == line::Friction::kLossless) k_.R = 0.0;  // R enters the modes only through the friction model
  const bool mixed = form_ == kPQ || form_ == kQP;

  // Internal variables, then the modes.
  const double qn = kPref / k_.Z0;  // flow scale matching the pressure scale
  switch (form_) {
    case kPQ: AddVariable({"Q2", "m^3/s", "flow leaving the line at b (= -b.q)", qn}); break;
    case kQP: AddVariable({"Q1", "m^3/s", "flow entering the line at a (= a.q)", qn}); break;
    case kPP:
      AddVariable({"theta_0", "m^3/s", "mean flow (rigid-column mode 0)", qn});
      if (has_w_) AddVariable({"w_0", "m^3/s", "friction state of mode 0", qn});
      break;
    case kQQ:
      AddVariable({"Q1", "m^3/s", "flow entering the line at a (= a.q)", qn});
      AddVariable({"Q2", "m^3/s", "flow leaving the line at b (= -b.q)", qn});
      AddVariable({"pi_0", "Pa", "mean pressure (capacitance mode 0)", kPref});
      break;
  }
  first_mode_ = num_locals();
  for (int k = 1; k <= n_; ++k) {
    const std::string s = std::to_string(k);
    AddVariable({"pi_" + s, "Pa", "pressure amplitude of mode " + s, kPref});
    AddVariable({"theta_" + s, "m^3/s", "flow amplitude of mode " + s, qn});
    if (has_w_) AddVariable({"w_" + s, "m^3/s", "friction state of mode " + s + " (flow through L_p)", qn});
    lam_.push_back(mixed ? (k - 0.5) * kPi : k * kPi);
    if (has_w_) {
      const line::RLMatch m = line::MatchRL(lam_.back() / k_.Dn);
      rp_.push_back(m.rho * k_.R);
      ra_.push_back(m.a_bar * k_.wv);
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
    if (form_ == kQQ) p.Fail("end_compliance", "the QQ form has the exact capacitance already (mode 0)");
  }
  sgn_ = form_ == kQP ? -1.0 : 1.0;
}

void ModalLine::Start(double* y, double* yp) const {
  // Steady flow q0 from a to b with p_a = p0 (1.7.4); at rest for q0 = 0.
  const double R = k_.R;
  double pa = p0_;
  double pb = pa - R * q0_;
  auto var = [&](int i) -> double& { return y[num_ports() + i]; };
  switch (form_) {
    case kPQ:
    case kQP: {
      // Line as seen from its pressure-input end: P1 there, Q0 towards the flow-input end.
      const double P1 = form_ == kPQ ? pa : pb;
      const double Q0 = form_ == kPQ ? q0_ : -q0_;
      double sum_pi = 0.0;
      for (int k = 1; k <= n_; ++k) {
        const int i = PiIndex(k) - num_ports();
        const double lam = lam_[k - 1];
        var(i + 1) = 2.0 * Sigma(k) * Q0 / lam;
        if (has_w_) var(i + 2) = var(i + 1);
        var(i) = 2.0 * P1 / lam - 2.0 * Sigma(k) * R * Q0 / (lam * lam);
        sum_pi += Sigma(k) * var(i);
      }
      var(0) = sgn_ * Q0;
      const double P2 = sum_pi + cg_ * P1 - ch_ * R * Q0;  // = P1 - R Q0 with the static correction
      (form_ == kPQ ? pb : pa) = P2;
      break;
    }
    case kPP:
      var(0) = q0_;
      if (has_w_) var(1) = q0_;
      for (int k = 1; k <= n_; ++k) {
        const int i = PiIndex(k) - num_ports();
        var(i) = 2.0 * (pa - Sk(k) * pb) / lam_[k - 1];
        var(i + 1) = 0.0;
        if (has_w_) var(i + 2) = 0.0;
      }
      break;
    case kQQ: {
      double sum = 0.0, alt = 0.0;
      for (int k = 1; k <= n_; ++k) {
        const int i = PiIndex(k) - num_ports();
        const double mu = lam_[k - 1];
        var(i + 1) = 2.0 * (1.0 - Sk(k)) * q0_ / mu;
        if (has_w_) var(i + 2) = var(i + 1);
        var(i) = R * var(i + 1) / mu;
        sum += var(i);
        alt += Sk(k) * var(i);
      }
      var(0) = q0_;
      var(1) = q0_;
      var(2) = pa - sum - rc_ * q0_;
      pb = var(2) + alt - rc_ * q0_;
      break;
    }
  }
  if (p0_given_) {
    y[kA] = pa;
    y[kB] = pb;
  }
  for (int i = 0; i < num_locals(); ++i) yp[i] = 0.0;
}

ModalLine::SlotInfo ModalLine::Describe(int local) const {
  if (local == kA) return {sPortA, 0};
  if (local == kB) return {sPortB, 0};
  if (local >= first_mode_) {
    const int rel = local - first_mode_;
    const int mode = rel / per_mode_ + 1;
    const int part = rel % per_mode_;
    return {part == 0 ? sPi : (part == 1 ? sTheta : sW), mode};
  }
  const int v = local - num_ports();
  switch (form_) {
    case kPQ:
    case kQP: return {sFlow2, 0};
    case kPP: return {v == 0 ? sTheta0 : sW0, 0};
    case kQQ: return {v == 0 ? sFlow1 : (v == 1 ? sFlow2 : sPi0), 0};
  }
  return {sPortA, 0};
}

bool ModalLine::MayDepend(int r, int c) const {
  const SlotInfo row = Describe(r), col = Describe(c);
  const bool same_mode = row.mode == col.mode;
  switch (form_) {
    case kPQ:
    case kQP: {
      const Slot pin = form_ == kPQ ? sPortA : sPortB;
      const Slot pout = form_ == kPQ ? sPortB : sPortA;
      if (row.slot == pin) return col.slot == sTheta || col.slot == sFlow2 || (cres_ > 0.0 && col.slot == pin);
      if (row.slot == pout) return col.slot == sFlow2;
      if (row.slot == sFlow2) return col.slot == pin || col.slot == pout || col.slot == sFlow2 || col.slot == sPi;
      if (row.slot == sPi) return (same_mode && (col.slot == sPi || col.slot == sTheta)) || col.slot == sFlow2;
      if (row.slot == sTheta) return (same_mode && (col.slot == sPi || col.slot == sTheta || col.slot == sW)) || col.slot == pin;
      if (row.slot == sW) return same_mode && (col.slot == sTheta || col.slot == sW);
      return false;
    }
    case kPP: {
      const bool port_col = col.slot == sPortA || col.slot == sPortB;
      if (row.slot == sPortA || row.slot == sPortB) {
        return col.slot == sTheta0 || col.slot == sTheta || (cres_ > 0.0 && col.slot == row.slot);
      }
      if (row.slot == sTheta0) return col.slot == sTheta0 || col.slot == sW0 || port_col;
      if (row.slot == sW0) return col.slot == sTheta0 || col.slot == sW0;
      if (row.slot == sPi) return same_mode && (col.slot == sPi || col.slot == sTheta);
      if (row.slot == sTheta) return (same_mode && (col.slot == sPi || col.slot == sTheta || col.slot == sW)) || port_col;
      if (row.slot == sW) return same_mode && (col.slot == sTheta || col.slot == sW);
      return false;
    }
    case kQQ: {
      if (row.slot == sPortA) return col.slot == sFlow1;
      if (row.slot == sPortB) return col.slot == sFlow2;
      if (row.slot == sFlow1) return col.slot == sPortA || col.slot == sPi0 || col.slot == sPi || col.slot == sFlow1;
      if (row.slot == sFlow2) return col.slot == sPortB || col.slot == sPi0 || col.slot == sPi || col.slot == sFlow2;
      if (row.slot == sPi0) return col.slot == sPi0 || col.slot == sFlow1 || col.slot == sFlow2;
      if (row.slot == sPi) {
        return (same_mode && (col.slot == sPi || col.slot == sTheta)) || col.slot == sFlow1 || col.slot == sFlow2;
      }
      if (row.slot == sTheta) return same_mode && (col.slot == sPi || col.slot == sTheta || col.slot == sW);
      if (row.slot == sW) return same_mode && (col.slot == sTheta || col.slot == sW);
      return false;
    }
  }
  return true;
}

bool ModalLine::WeakDependence(int r, int c) const {
  // The (1 - g_N) Q2 feedthrough into the pressure-input end's flow (1.8.1): formally it
  // makes "flow source at the pressure-input end" solvable, with gain 1/(1 - g_N).
  if (form_ != kPQ && form_ != kQP) return false;
  const int pin = form_ == kPQ ? kA : kB;
  return r == pin && Describe(c).slot == sFlow2;
}

void ModalLine::CheckTermination(int port, const core::Termination& t, std::string& error,
                                 std::string& warning) const {
  line::EndDescription end{this, line::FormName(form_), port == kA ? "a" : "b", line::EndKind::kFlowOutput, true, "", k_.Z0,
                           0.0};
  const bool mixed = form_ == kPQ || form_ == kQP;
  end.w1 = (mixed ? 0.5 * kPi : kPi) / k_.T;
  const bool pressure_input = form_ == kPP || (form_ == kPQ && port == kA) || (form_ == kQP && port == kB);
  end.pressure_input = pressure_input;
  if (pressure_input) {
    end.kind = cres_ > 0.0 ? line::EndKind::kCapacitive : line::EndKind::kFlowOutput;
    end.other_forms = port == kA ? "QP or QQ" : "PQ or QQ";
  } else {
    const double feedthrough = form_ == kQQ ? rc_ : ch_ * k_.R;
    end.kind = feedthrough > 0.0 ? line::EndKind::kPressureFeedthrough : line::EndKind::kPressureStiff;
    end.other_forms = port == kA ? "PQ or PP" : "QP or PP";
  }
  line::CheckLineEnd(end, t, error, warning);
}

}  // namespace hydromech::hydraulic
