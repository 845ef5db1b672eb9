// Hand-written reference implementation of the reduced brake system (3.167).
// See reduced_brake_reference.hpp. Equation numbers are the thesis's; the
// errata it corrects are listed in docs/validation.md.
#include "benchmarks/reference/reduced_brake_reference.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace hydromech::reference {
namespace {

using core::InputError;
using core::SolverError;

constexpr double kPi = std::numbers::pi;
constexpr int kNumStates = 5;
constexpr int kMaxBisection = 400;

/// Root of a function with f(lo) and f(hi) of opposite sign, to full double precision.
template <typename F>
double Bisect(F f, double lo, double hi) {
  double f_lo = f(lo);
  const double f_hi = f(hi);
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if ((f_lo > 0.0) == (f_hi > 0.0)) {
    throw SolverError("reference: bisection bracket has no sign change");
  }
  for (int i = 0; i < kMaxBisection; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= std::min(lo, hi) || mid >= std::max(lo, hi)) return mid;  // bracket is one ulp
    const double f_mid = f(mid);
    if (f_mid == 0.0) return mid;
    if ((f_mid > 0.0) == (f_lo > 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError("reference parameters: " + what);
}

void ValidateParameters(const ReferenceParameters& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  Require(positive(p.rho), "rho must be > 0");
  Require(positive(p.nu), "nu must be > 0");
  Require(positive(p.beta_l), "beta_l must be > 0");
  Require(non_negative(p.R), "R must be >= 0");
  Require(positive(p.gamma), "gamma must be > 0");
  Require(positive(p.P0), "P0 must be > 0");
  Require(std::isfinite(p.PS) && std::isfinite(p.PR) && p.PS > p.PR, "PS must exceed PR");
  Require(p.PR > -p.P0, "PR must be above absolute vacuum (PR > -P0)");
  Require(positive(p.V0), "V0 must be > 0");
  Require(positive(p.m), "m must be > 0");
  Require(positive(p.L), "L must be > 0");
  Require(positive(p.A), "A must be > 0");
  Require(positive(p.F0), "F0 must be > 0");
  Require(p.N >= 1, "N must be >= 1");
  Require(non_negative(p.K), "K must be >= 0");
  Require(positive(p.E0), "E0 must be > 0");
  Require(non_negative(p.Emax), "Emax must be >= 0");
  Require(positive(p.tau), "tau must be > 0");
  Require(positive(p.wl) && positive(p.hl) && positive(p.tl), "wl, hl, tl must be > 0");
  Require(positive(p.E_s), "E_s must be > 0");
  Require(std::isfinite(p.nu_s) && p.nu_s > -1.0 && p.nu_s < 1.0, "nu_s must be in (-1, 1)");
  Require(positive(p.Di) && positive(p.Do) && p.Do > p.Di, "Do > Di > 0 required");
  Require(positive(p.h0) && positive(p.t_s), "h0, t_s must be > 0");
  Require(p.Nd >= 1, "Nd must be >= 1");
  Require(positive(p.omega0), "omega0 must be > 0");
  Require(non_negative(p.zeta), "zeta must be >= 0");
  Require(positive(p.delta) && positive(p.Cd), "delta, Cd must be > 0");
  Require(positive(p.w) && positive(p.x0), "w, x0 must be > 0");
  // 4.11 is feasible (k > 0) only for PA(x0)/PS > 0.8.
  Require(std::isfinite(p.PA_x0) && p.PA_x0 > 0.8 && p.PA_x0 < 1.0, "PA_x0 must be in (0.8, 1)");
  Require(std::isfinite(p.u0), "u0 must be finite");
}

// ---------------------------------------------------------------------------
// CVODE glue.

struct UserData {
  const ReducedBrakeModel* model = nullptr;
  double u = 0.0;
  std::string last_error;
};

ReferenceState ToState(N_Vector y) {
  const double* d = N_VGetArrayPointer(y);
  return ReferenceState{d[0], d[1], d[2], d[3], d[4]};
}

bool InDomain(const ReducedBrakeModel& model, const ReferenceState& s) {
  const ReferenceParameters& p = model.parameters();
  const double volume = p.V0 - 2.0 * p.N * p.A * s.x;
  return std::isfinite(s.p) && std::isfinite(s.x) && s.p + p.P0 > 0.0 && volume > 0.0;
}

int Rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<UserData*>(user_data);
  const ReferenceState s = ToState(y);
  if (!InDomain(*data->model, s)) return 1;  // recoverable: CVODE retries with a smaller step
  const StateDerivative f = data->model->Derivatives(data->u, s);
  double* out = N_VGetArrayPointer(ydot);
  for (int i = 0; i < kNumStates; ++i) out[i] = f[i];
  return 0;
}

int Jac(sunrealtype /*t*/, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
        N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  auto* data = static_cast<UserData*>(user_data);
  const ReferenceState s = ToState(y);
  if (!InDomain(*data->model, s)) return 1;
  const StateJacobian j = data->model->Jacobian(s);
  for (int r = 0; r < kNumStates; ++r) {
    for (int c = 0; c < kNumStates; ++c) SM_ELEMENT_D(jac, r, c) = j[r][c];
  }
  return 0;
}

void ErrHandler(int error_code, const char* module, const char* function, char* msg,
                void* user_data) {
  auto* data = static_cast<UserData*>(user_data);
  data->last_error = std::string(module) + "/" + function + " (" + std::to_string(error_code) +
                     "): " + msg;
}

/// Owns the SUNDIALS objects.
class CvodeSession {
 public:
  CvodeSession() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw SolverError("reference: SUNContext_Create failed");
    y_ = N_VNew_Serial(kNumStates, ctx_);
    atol_ = N_VNew_Serial(kNumStates, ctx_);
    dky_ = N_VNew_Serial(kNumStates, ctx_);
    mat_ = SUNDenseMatrix(kNumStates, kNumStates, ctx_);
    if (y_ == nullptr || atol_ == nullptr || dky_ == nullptr || mat_ == nullptr) {
      throw SolverError("reference: SUNDIALS allocation failed");
    }
    ls_ = SUNLinSol_Dense(y_, mat_, ctx_);
    mem_ = CVodeCreate(CV_BDF, ctx_);  // BDF; the default nonlinear solver is Newton
    if (ls_ == nullptr || mem_ == nullptr) throw SolverError("reference: CVODE creation failed");
  }
  ~CvodeSession() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (mat_ != nullptr) SUNMatDestroy(mat_);
    if (dky_ != nullptr) N_VDestroy(dky_);
    if (atol_ != nullptr) N_VDestroy(atol_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;

  void* mem() const { return mem_; }
  N_Vector y() const { return y_; }
  N_Vector atol() const { return atol_; }
  N_Vector dky() const { return dky_; }
  SUNMatrix mat() const { return mat_; }
  SUNLinearSolver ls() const { return ls_; }

 private:
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector atol_ = nullptr;
  N_Vector dky_ = nullptr;
  SUNMatrix mat_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
};

void Check(int flag, const char* call, const UserData& data) {
  if (flag < 0) {
    std::string msg = std::string("reference: ") + call + " failed: " + CVodeGetReturnFlagName(flag);
    if (!data.last_error.empty()) msg += " -- " + data.last_error;
    throw SolverError(msg);
  }
}

void SetFromState(N_Vector y, const ReferenceState& s) {
  double* d = N_VGetArrayPointer(y);
  d[0] = s.x_spool;
  d[1] = s.v_spool;
  d[2] = s.p;
  d[3] = s.x;
  d[4] = s.v;
}

void Record(ReferenceResult& r, double t, const double* d) {
  r.t.push_back(t);
  r.x_spool.push_back(d[0]);
  r.v_spool.push_back(d[1]);
  r.p.push_back(d[2]);
  r.x.push_back(d[3]);
  r.v.push_back(d[4]);
}

/// Value held just before t: the last point with t_i < t (first value before the table).
double HoldInputBefore(const std::vector<std::pair<double, double>>& u_points, double t) {
  double value = u_points.front().second;
  for (const auto& [ti, ui] : u_points) {
    if (ti < t) value = ui;
    else break;
  }
  return value;
}

}  // namespace

// ---------------------------------------------------------------------------
// Model.

ReducedBrakeModel::ReducedBrakeModel(const ReferenceParameters& params) : params_(params) {
  ValidateParameters(params_);
  const ReferenceParameters& p = params_;
  mu_ = p.nu * p.rho;
  k1_ = 1.0 / (p.delta * p.delta);  // (3.93)
  k2_ = 1.0 / (p.Cd * p.Cd);
  // (4.11): with blocked ports at x = x0, f = 4 (1+k)^2 and r = (PA-PR)/(PS-PR) = f/(1+f),
  // so k = 0.5*sqrt(r/(1-r)) - 1 (= 0.5*sqrt(PA/(PS-PA)) - 1 for PR = 0).
  k_leak_ = 0.5 * std::sqrt(p.PA_x0 / (1.0 - p.PA_x0)) - 1.0;
  // (3.131)
  const double d = p.Do / p.Di;
  alpha_ = (1.0 / kPi) * std::pow((d - 1.0) / d, 2) / ((d + 1.0) / (d - 1.0) - 2.0 / std::log(d));
  // (3.130) force coefficient 4E t^4/((1-nu^2) alpha Do^2)
  disc_coeff_ = 4.0 * p.E_s * std::pow(p.t_s, 4) /
                ((1.0 - p.nu_s * p.nu_s) * alpha_ * p.Do * p.Do);
  lining_area_ = p.wl * p.hl;
  stand_area_ = 2.0 * p.N * p.A;

  // Preload (3.159). Lining: sigma is increasing for eps > 0 (E0 > 0).
  const double target_stress = p.F0 / lining_area_;
  double eps_hi = 1e-3;
  for (int i = 0; LiningStress(eps_hi) < target_stress; ++i) {
    eps_hi *= 2.0;
    Require(i < 200, "lining cannot carry F0");
  }
  preload_.eps10 = Bisect([&](double e) { return LiningStress(e) - target_stress; }, 0.0, eps_hi);
  // Springs: the stack is flat at S = Nd*h0; F0 must be reached before.
  const double s_flat = p.Nd * p.h0;
  Require(StackForce(s_flat) >= p.F0, "disc spring stack is flat before reaching F0");
  preload_.s20 = Bisect([&](double s) { return StackForce(s) - p.F0; }, 0.0, s_flat);
}

double ReducedBrakeModel::EffectiveBulkModulus(double p) const {
  // (3.49): beta_e = beta_l (R + g) / (R beta_l/(gamma (P+P0)) + g), g = (1+P/P0)^(1/gamma)
  const ReferenceParameters& q = params_;
  const double p_abs = p + q.P0;
  const double g = std::pow(p_abs / q.P0, 1.0 / q.gamma);
  return q.beta_l * (q.R + g) / (q.R * q.beta_l / (q.gamma * p_abs) + g);
}

double ReducedBrakeModel::EffectiveBulkModulusDerivative(double p) const {
  const ReferenceParameters& q = params_;
  const double p_abs = p + q.P0;
  const double g = std::pow(p_abs / q.P0, 1.0 / q.gamma);
  const double dg = g / (q.gamma * p_abs);
  const double num = q.R + g;
  const double den = q.R * q.beta_l / (q.gamma * p_abs) + g;
  const double dden = -q.R * q.beta_l / (q.gamma * p_abs * p_abs) + dg;
  return q.beta_l * (dg * den - num * dden) / (den * den);
}

// (3.99), rewritten without the cancellation of -k1 mu + sqrt(...):
//   Q = pi Dh^3 dp / (k1 mu + sqrt(mu^2 k1^2 + 8 k2 rho Dh^2 |dp|)),  Dh^2 = 4A/pi.
// Sign-preserving; dQ/d(dp) at 0 is pi delta^2 Dh^3/(2 mu) (3.100).
double ReducedBrakeModel::OrificeFlow(double area, double dp) const {
  const double dh2 = 4.0 * area / kPi;
  const double dh = std::sqrt(dh2);
  const double a = k1_ * mu_;
  const double s = std::sqrt(a * a + 8.0 * k2_ * params_.rho * dh2 * std::abs(dp));
  return kPi * dh2 * dh * dp / (a + s);
}

double ReducedBrakeModel::OrificeFlowDp(double area, double dp) const {
  const double dh2 = 4.0 * area / kPi;
  const double dh = std::sqrt(dh2);
  const double a = k1_ * mu_;
  const double b = 8.0 * k2_ * params_.rho * dh2;
  const double s = std::sqrt(a * a + b * std::abs(dp));
  // d/d(dp) [dp/(a+s)] = ((a+s) - |dp| b/(2s)) / (a+s)^2
  return kPi * dh2 * dh * ((a + s) - std::abs(dp) * b / (2.0 * s)) / ((a + s) * (a + s));
}

double ReducedBrakeModel::OrificeFlowDa(double area, double dp) const {
  const double dh2 = 4.0 * area / kPi;
  const double dh = std::sqrt(dh2);
  const double a = k1_ * mu_;
  const double b0 = 8.0 * k2_ * params_.rho;
  const double s = std::sqrt(a * a + b0 * dh2 * std::abs(dp));
  const double ds_ddh = b0 * dh * std::abs(dp) / s;
  const double dq_ddh = kPi * dp * (3.0 * dh2 * (a + s) - dh2 * dh * ds_ddh) / ((a + s) * (a + s));
  return dq_ddh * dh / (2.0 * area);  // dDh/dA = Dh/(2A)
}

ValveAreas ReducedBrakeModel::Areas(double spool) const {
  // Section 5 (3.119), with erratum 1 for A_AT.
  const double w = params_.w, x0 = params_.x0, k = k_leak_;
  if (spool >= 0.0) return {w * (x0 + spool), w * x0 * x0 / (x0 + k * spool)};
  return {w * x0 * x0 / (x0 - k * spool), w * (x0 - spool)};
}

ValveAreas ReducedBrakeModel::AreasDerivative(double spool) const {
  const double w = params_.w, x0 = params_.x0, k = k_leak_;
  if (spool >= 0.0) {
    const double den = x0 + k * spool;
    return {w, -w * x0 * x0 * k / (den * den)};
  }
  const double den = x0 - k * spool;
  return {w * x0 * x0 * k / (den * den), -w};
}

double ReducedBrakeModel::ValveFlow(double spool, double p) const {
  // (3.114) port A, (3.167h-i): dp = PS - p on P->A, p - PR on A->T.
  const ValveAreas a = Areas(spool);
  return OrificeFlow(a.a_sa, params_.PS - p) - OrificeFlow(a.a_at, p - params_.PR);
}

double ReducedBrakeModel::LiningStress(double eps) const {
  // (3.142): sigma = E0 eps + (Emax-E0)(eps - tau (1 - exp(-eps/tau))), 0 for eps <= 0.
  if (eps <= 0.0) return 0.0;
  const double tau = params_.tau;
  return params_.E0 * eps + (params_.Emax - params_.E0) * (eps + tau * std::expm1(-eps / tau));
}

double ReducedBrakeModel::LiningModulus(double eps) const {
  if (eps <= 0.0) return 0.0;
  return params_.E0 + (params_.Emax - params_.E0) * (-std::expm1(-eps / params_.tau));
}

double ReducedBrakeModel::LiningForce(double x) const {
  return lining_area_ * LiningStress(preload_.eps10 + x / params_.tl);
}

double ReducedBrakeModel::DiscForce(double s) const {
  // (3.130): F = C (s/t) ((h0/t - s/t)(h0/t - s/(2t)) + 1)
  const double t = params_.t_s, h = params_.h0 / t, r = s / t;
  return disc_coeff_ * r * ((h - r) * (h - 0.5 * r) + 1.0);
}

double ReducedBrakeModel::DiscStiffness(double s) const {
  // (3.134): dF/ds = C/(2 t^3) (3 s^2 - 6 h0 s + 2 (t^2 + h0^2))
  const double t = params_.t_s, h0 = params_.h0;
  return disc_coeff_ / (2.0 * t * t * t) * (3.0 * s * s - 6.0 * h0 * s + 2.0 * (t * t + h0 * h0));
}

double ReducedBrakeModel::SpringForce(double x) const { return StackForce(preload_.s20 - x); }

double ReducedBrakeModel::StopForce(double x) const {
  return std::max(0.0, -params_.K * (x + params_.L));
}

double ReducedBrakeModel::PistonForce(double x, double p) const {
  // (3.144) without edge friction.
  return -params_.A * p - LiningForce(x) + SpringForce(x) + StopForce(x);
}

double ReducedBrakeModel::SteadyPressure(double spool) const {
  // Q(spool, p) decreases in p: Q(PR) = Q_SA > 0, Q(PS) = -Q_AT < 0.
  return Bisect([&](double p) { return ValveFlow(spool, p); }, params_.PR, params_.PS);
}

double ReducedBrakeModel::SteadyPosition(double p) const {
  // PistonForce decreases in x; expand a bracket around [-L, 0].
  auto g = [&](double x) { return PistonForce(x, p); };
  double lo = -params_.L, hi = 0.0;
  for (double d = 1e-9; g(lo) < 0.0; d *= 4.0) {
    lo = -params_.L - d;
    if (d > 1.0) throw SolverError("reference: no steady piston position (release side)");
  }
  for (double d = 1e-9; g(hi) > 0.0; d *= 4.0) {
    hi = d;
    if (d > params_.tl) throw SolverError("reference: no steady piston position (apply side)");
  }
  return Bisect(g, lo, hi);
}

ReferenceState ReducedBrakeModel::SteadyState(double u) const {
  ReferenceState s;
  s.x_spool = u + params_.u0;  // x2' = 0 with x2 = 0
  s.v_spool = 0.0;
  s.p = SteadyPressure(s.x_spool);
  s.x = SteadyPosition(s.p);
  s.v = 0.0;
  return s;
}

StateDerivative ReducedBrakeModel::Derivatives(double u, const ReferenceState& s) const {
  const ReferenceParameters& q = params_;
  const double w0 = q.omega0;
  const double volume = q.V0 - stand_area_ * s.x;  // (3.165)
  StateDerivative f;
  f[0] = s.v_spool;                                                                  // (3.167a)
  f[1] = -w0 * w0 * s.x_spool - 2.0 * q.zeta * w0 * s.v_spool + w0 * w0 * (u + q.u0);  // (3.167b)
  f[2] = EffectiveBulkModulus(s.p) / volume * (ValveFlow(s.x_spool, s.p) + stand_area_ * s.v);
  f[3] = s.v;                                                                        // (3.167d)
  f[4] = PistonForce(s.x, s.p) / q.m;  // (3.167e) with erratum 2: 1/m
  return f;
}

StateJacobian ReducedBrakeModel::Jacobian(const ReferenceState& s) const {
  const ReferenceParameters& q = params_;
  const double w0 = q.omega0;
  StateJacobian j{};
  j[0][1] = 1.0;
  j[1][0] = -w0 * w0;
  j[1][1] = -2.0 * q.zeta * w0;

  const double volume = q.V0 - stand_area_ * s.x;
  const double beta = EffectiveBulkModulus(s.p);
  const ValveAreas a = Areas(s.x_spool);
  const ValveAreas da = AreasDerivative(s.x_spool);
  const double dp_sa = q.PS - s.p, dp_at = s.p - q.PR;
  const double flow = OrificeFlow(a.a_sa, dp_sa) - OrificeFlow(a.a_at, dp_at) + stand_area_ * s.v;
  const double dq_dx1 = OrificeFlowDa(a.a_sa, dp_sa) * da.a_sa - OrificeFlowDa(a.a_at, dp_at) * da.a_at;
  const double dq_dp = -OrificeFlowDp(a.a_sa, dp_sa) - OrificeFlowDp(a.a_at, dp_at);
  j[2][0] = beta / volume * dq_dx1;
  j[2][2] = EffectiveBulkModulusDerivative(s.p) / volume * flow + beta / volume * dq_dp;
  j[2][3] = beta * flow * stand_area_ / (volume * volume);
  j[2][4] = beta / volume * stand_area_;

  j[3][4] = 1.0;

  const double eps = preload_.eps10 + s.x / q.tl;
  double dforce_dx = -lining_area_ * LiningModulus(eps) / q.tl -
                     DiscStiffness((preload_.s20 - s.x) / q.Nd) / q.Nd;
  if (s.x + q.L < 0.0) dforce_dx -= q.K;
  j[4][2] = -q.A / q.m;
  j[4][3] = dforce_dx / q.m;
  return j;
}

// ---------------------------------------------------------------------------
// Free functions.

double HoldInput(const std::vector<std::pair<double, double>>& u_points, double t) {
  if (u_points.empty()) throw InputError("reference: empty input table");
  double value = u_points.front().second;
  for (const auto& [ti, ui] : u_points) {
    if (ti <= t) value = ui;
    else break;
  }
  return value;
}

double SteadyPressure(const ReferenceParameters& params, double spool) {
  return ReducedBrakeModel(params).SteadyPressure(spool);
}

double ValveFlow(const ReferenceParameters& params, double spool, double p) {
  return ReducedBrakeModel(params).ValveFlow(spool, p);
}

Preload ComputePreload(const ReferenceParameters& params) { return ReducedBrakeModel(params).preload(); }

ReferenceResult SimulateReference(const ReferenceParameters& params,
                                  const std::vector<std::pair<double, double>>& u_points,
                                  double t_end, double output_interval, double rtol,
                                  const ReferenceOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!(std::isfinite(t_end) && t_end > 0.0)) throw InputError("reference: t_end must be > 0");
  if (!(std::isfinite(output_interval) && output_interval > 0.0)) {
    throw InputError("reference: output_interval must be > 0");
  }
  if (!(std::isfinite(rtol) && rtol > 0.0)) throw InputError("reference: rtol must be > 0");
  if (u_points.empty()) throw InputError("reference: empty input table");
  for (std::size_t i = 0; i < u_points.size(); ++i) {
    if (!std::isfinite(u_points[i].first) || !std::isfinite(u_points[i].second)) {
      throw InputError("reference: non-finite input point " + std::to_string(i));
    }
    if (i > 0 && u_points[i].first < u_points[i - 1].first) {
      throw InputError("reference: input times must be non-decreasing (point " + std::to_string(i) + ")");
    }
  }
  for (double n : options.nominal) {
    if (!(std::isfinite(n) && n > 0.0)) throw InputError("reference: nominals must be > 0");
  }

  const ReducedBrakeModel model(params);

  // Segment ends: every table time in (0, t_end) where the held value changes, then t_end.
  std::vector<double> seg_end;
  for (const auto& point : u_points) {
    const double ti = point.first;
    if (ti <= 0.0 || ti >= t_end) continue;
    if (!seg_end.empty() && seg_end.back() == ti) continue;
    if (HoldInput(u_points, ti) != HoldInputBefore(u_points, ti)) seg_end.push_back(ti);
  }
  seg_end.push_back(t_end);

  // Output grid k*output_interval, clamped to and closed by t_end.
  std::vector<double> t_out;
  const long n_grid = static_cast<long>(std::floor(t_end / output_interval + 1e-9));
  t_out.reserve(static_cast<std::size_t>(n_grid) + 2);
  for (long k = 0; k <= n_grid; ++k) t_out.push_back(std::min(k * output_interval, t_end));
  if (t_end - t_out.back() > 1e-9 * output_interval) t_out.push_back(t_end);

  ReferenceResult result;
  for (auto* v : {&result.t, &result.x_spool, &result.v_spool, &result.p, &result.x, &result.v}) {
    v->reserve(t_out.size());
  }

  // Initial state: at rest for u(0).
  UserData data;
  data.model = &model;
  data.u = HoldInput(u_points, 0.0);
  const ReferenceState s0 = model.SteadyState(data.u);

  CvodeSession cv;
  SetFromState(cv.y(), s0);
  Record(result, 0.0, N_VGetArrayPointer(cv.y()));
  std::size_t next_out = 1;

  double* atol = N_VGetArrayPointer(cv.atol());
  for (int i = 0; i < kNumStates; ++i) atol[i] = rtol * options.nominal[i];

  void* mem = cv.mem();
  Check(CVodeInit(mem, Rhs, 0.0, cv.y()), "CVodeInit", data);
  Check(CVodeSetUserData(mem, &data), "CVodeSetUserData", data);
  Check(CVodeSetErrHandlerFn(mem, ErrHandler, &data), "CVodeSetErrHandlerFn", data);
  Check(CVodeSVtolerances(mem, rtol, cv.atol()), "CVodeSVtolerances", data);
  Check(CVodeSetLinearSolver(mem, cv.ls(), cv.mat()), "CVodeSetLinearSolver", data);
  Check(CVodeSetJacFn(mem, options.analytic_jacobian ? Jac : nullptr), "CVodeSetJacFn", data);

  auto accumulate_counters = [&] {
    long nst = 0, nfe = 0, nje = 0, nfe_ls = 0;
    Check(CVodeGetNumSteps(mem, &nst), "CVodeGetNumSteps", data);
    Check(CVodeGetNumRhsEvals(mem, &nfe), "CVodeGetNumRhsEvals", data);
    Check(CVodeGetNumJacEvals(mem, &nje), "CVodeGetNumJacEvals", data);
    Check(CVodeGetNumLinRhsEvals(mem, &nfe_ls), "CVodeGetNumLinRhsEvals", data);
    result.steps += nst;
    result.rhs_evals += nfe + nfe_ls;
    result.jac_evals += nje;
  };

  double t = 0.0;
  long calls = 0;
  for (std::size_t seg = 0; seg < seg_end.size(); ++seg) {
    const double t_stop = seg_end[seg];
    if (seg > 0) {
      // Restart at the discontinuity of u with the state reached exactly there.
      data.u = HoldInput(u_points, t);
      Check(CVodeReInit(mem, t, cv.y()), "CVodeReInit", data);
    }
    Check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime", data);
    const bool last = seg + 1 == seg_end.size();
    for (;;) {
      sunrealtype t_ret = t;
      const int flag = CVode(mem, t_stop, cv.y(), &t_ret, CV_ONE_STEP);
      Check(flag, "CVode", data);
      if (++calls > options.max_steps) {
        throw SolverError("reference: more than " + std::to_string(options.max_steps) + " steps");
      }
      const bool reached = flag == CV_TSTOP_RETURN || t_ret >= t_stop;
      // Dense output of every grid point passed by this step (no step shrinking).
      while (next_out < t_out.size() && (t_out[next_out] <= t_ret || (last && reached))) {
        const double te = std::min(t_out[next_out], static_cast<double>(t_ret));
        const double* d = N_VGetArrayPointer(cv.y());
        if (te != t_ret) {
          Check(CVodeGetDky(mem, te, 0, cv.dky()), "CVodeGetDky", data);
          d = N_VGetArrayPointer(cv.dky());
        }
        Record(result, t_out[next_out], d);
        ++next_out;
      }
      t = t_ret;
      if (reached) break;
    }
    t = t_stop;
    accumulate_counters();
    result.segments += 1;
  }

  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace hydromech::reference
