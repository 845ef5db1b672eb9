#include "solvers/transient.hpp"

#include <idas/idas.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <iomanip>
#include <limits>
#include <cmath>
#include <deque>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/consistent_init.hpp"
#include "solvers/forward_sensitivities.hpp"
#include "solvers/sensitivity.hpp"
#include "solvers/steady_state.hpp"
#include "solvers/sundials_adapter.hpp"

namespace hydromech::solvers {

namespace {

int IdaResidual(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  const SundialsWorkspace* ws = static_cast<const IdaUserData*>(user)->workspace;
  ws->Residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  const double* f = N_VGetArrayPointer(r);
  for (sunindextype i = 0, n = N_VGetLength(r); i < n; ++i) {
    if (!std::isfinite(f[i])) return 1;  // recoverable: IDA retries with a smaller step
  }
  return 0;
}

int IdaJacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J, void* user, N_Vector,
                N_Vector, N_Vector) {
  const SundialsWorkspace* ws = static_cast<const IdaUserData*>(user)->workspace;
  ws->FillJacobian(J, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 1.0, cj);
  return 0;
}

// IDA's error weights 1 / (rtol |y_i| + atol_i) in one pass; IDA's own takes four vector
// operations (absolute value, linear sum, minimum, inverse) at every step, 3.6 % of a run on
// the reduced brake system. -1 (IDA stops) where a weight would not be positive, as its own.
int IdaErrorWeights(N_Vector y, N_Vector ewt, void* user) {
  const auto* u = static_cast<const IdaUserData*>(user);
  const double* yd = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(ewt);
  for (sunindextype i = 0, n = N_VGetLength(y); i < n; ++i) {
    const double tolerance = u->rtol * std::abs(yd[i]) + u->atol[i];
    if (!(tolerance > 0.0)) return -1;
    w[i] = 1.0 / tolerance;
  }
  return 0;
}

class Ida {
 public:
  explicit Ida(const SundialsWorkspace& ws) : mem_(IDACreate(ws.context())) {
    if (mem_ == nullptr) throw core::SolverError("cannot create IDA");
    IDASetErrHandlerFn(mem_, CaptureSundialsError, &error_);
  }
  ~Ida() { IDAFree(&mem_); }
  Ida(const Ida&) = delete;
  Ida& operator=(const Ida&) = delete;
  void* get() const { return mem_; }
  const std::string& error() const { return error_; }
  void ClearError() { error_.clear(); }

 private:
  void* mem_;
  std::string error_;
};

void Check(int flag, const char* what, const Ida& ida) {
  if (flag < 0) {
    throw core::SolverError(std::string(what) + " failed: " + OwnedFlagName(IDAGetReturnFlagName(flag)) +
                            (ida.error().empty() ? "" : " (" + ida.error() + ")"));
  }
}

std::string FlagName(int flag) { return OwnedFlagName(IDAGetReturnFlagName(flag)); }

struct EventRecord {
  double t;
  int mode;
  double from, to;
};

// Limits of the event machinery (docs/events.md).
constexpr int kMaxSettleRounds = 12;       // mode flips at one instant before "no consistent mode"
constexpr int kZenoEvents = 200;           // events within one burst window: chattering
constexpr double kZenoWindow = 1e-7;       // burst window as a fraction of the simulated span,
constexpr double kZenoSpan = 10.0;         // at most of 10 s
constexpr int kHistory = 8;                // events and steps kept for failure messages
constexpr double kReleaseDwell = 1e-3;     // a chattering component's modes are free for this
                                           // fraction of the span (at most of 10 s), then held again
constexpr int kMaxReleases = 200;          // releases per run before chattering is an error
// A stall (docs/events.md): within a window of steps, convergence failures on a large share
// of them while the time advanced is a negligible share of the span.
constexpr long kStallWindow = 500;          // steps per check
constexpr double kStallFailureShare = 0.2;  // convergence failures per step
constexpr double kStallAdvance = 1e-5;      // of the span (at most of 10 s) per window
constexpr double kMinReducedShare = 0.02;  // of the unknowns the reduction must remove to be used
constexpr int kLowOrder = 2;                // BDF order in a dwell (BDF1-2 are A-stable)
constexpr int kMaxOrder = 5;                // IDA's default and allocation (simulation.max_order caps it)
constexpr long kPseudoMaxSteps = 1000000;  // pseudo-transient steady state: an oscillating
                                           // (unstable) operating point never rests
constexpr long kPolishEvery = 2000;        // steps between Newton attempts from its state

// One transient run: IDA with the exact Jacobian, stops at breakpoints and events,
// re-initialises there, output by interpolation. The discrete state (held modes,
// left limit) is owned here and handed to the workspace by pointer.
class TransientRun {
 public:
  TransientRun(const core::Network& net, const SimulationOptions& o, const OutputFn& output,
               const ProgressFn& progress)
      : net_(net), o_(o), output_(output), progress_(progress) {}

  SolverStats Run();
  /// Pseudo-transient continuation: inputs frozen at t0, no breakpoints, start values
  /// as given; Run stops once the state rests (every |y'_j| t / nominal_j < tol).
  void FreezeInputs() { pseudo_ = true; }
  /// Forward sensitivities along (solvers/sensitivity.hpp): output through `output` instead of
  /// the run's OutputFn. Both must outlive Run.
  void WithSensitivities(const SensitivityRequest& request, const SensitivityOutputFn& output) {
    sens_request_ = &request;
    sens_output_ = &output;
  }
  bool rested() const { return rested_; }
  /// The full state at the end of Run.
  const std::vector<double>& final_state() const { return y_full_; }

 private:
  void Setup();
  void ConfigureIda();
  void Integrate(double tb);
  bool TakeStep(double tb);
  void EmitUpTo(double t);
  void Emit(double t, const double* y, bool interpolated);
  void ReInit(double t);
  void Restart(double t, double t_next);
  void ConsistentIC(double t, double t_next);
  ConsistentInitResult ExactNewtonIC(double t, double t_next);
  void AlgebraicDerivatives(double t, double t_next);
  void Settle(double t, double t_next, std::vector<char> crossed);
  void GuardsNow(double* g);
  bool CrossedGuard(double t_prev);
  void Snapshot();
  std::vector<char> InvalidModes(double t);
  void RecordEvents(double t, const std::vector<int>& changed, const std::vector<double>& before);
  void Release(double t);
  void Rehold(double tb);
  void Recover(double tb, const std::string& why);
  void WatchForStall(double tb);
  void LimitOrder(double until);  // BDF order <= kLowOrder until then (WatchForStall restores it)
  int MaxOrder() const { return static_cast<int>(o_.max_order); }  // simulation.max_order, 1-5
  /// The span the dwell and Zeno fractions refer to: the run's, at most kZenoSpan.
  double Span() const { return std::min(o_.t_end - o_.t0, kZenoSpan); }
  void Accumulate();
  const double* Full(double t, const double* yr, const double* ypr);
  std::string Describe(const std::string& headline) const;

  const core::Network& net_;
  const SimulationOptions& o_;
  const OutputFn& output_;
  ProgressFn progress_;  // a copy: callers pass nullptr, a temporary
  SolverStats stats_;
  core::Discrete discrete_;
  std::optional<core::ReducedDae> dae_;
  std::optional<SundialsWorkspace> ws_;
  std::optional<Ida> ida_;
  IdaUserData user_;  // IDAS's user data: the workspace, the sensitivities
  const SensitivityRequest* sens_request_ = nullptr;
  const SensitivityOutputFn* sens_output_ = nullptr;
  std::unique_ptr<ForwardSensitivities> sens_;  // nullptr: a plain run (destroyed before ws_)
  int n_ = 0;
  N_Vector y_ = nullptr, yp_ = nullptr, yout_ = nullptr, ypout_ = nullptr, y2_ = nullptr, yp2_ = nullptr;
  N_Vector id_ = nullptr;
  std::vector<double> y_full_, yp_full_, g_, g2_, y_last_, yp_last_;
  std::unique_ptr<bool[]> crossed_;  // per mode, for ApplyEvent
  std::vector<double> g_prev_, g_now_, g_mid_;  // guards at the last step, now, while locating
  std::vector<char> crossed_now_;
  double t_ = 0.0, t_last_ = 0.0, t_eps_ = 0.0;
  long k_out_ = 0, n_out_ = 0;
  long tiny_steps_ = 0;
  double recovered_at_ = -1.0;  // time of the last recovery (one per point)
  double burst_start_ = -1.0;
  int burst_events_ = 0;
  std::vector<int> burst_by_instance_;  // mode changes per instance in the current burst
  std::vector<double> released_until_;  // per instance; +inf: held
  double next_rehold_ = std::numeric_limits<double>::infinity();
  int releases_ = 0;
  long window_steps_ = 0;  // stall watch: steps and convergence failures since window_t0_
  long window_failures0_ = 0;
  double window_t0_ = 0.0;
  double low_order_until_ = -1.0;  // IDA's order is limited to kLowOrder before this time
  std::deque<EventRecord> events_;
  std::array<std::pair<double, double>, kHistory> steps_{};  // (t, h) of the last steps, a ring
  long step_count_ = 0;
  bool pseudo_ = false, rested_ = false;
  long pseudo_steps_ = 0;
  bool AtRest() const;
  bool Polish();
};

double OutputTime(const SimulationOptions& o, long k) { return std::min(o.t0 + k * o.output_interval, o.t_end); }

const double* TransientRun::Full(double t, const double* yr, const double* ypr) {
  dae_->Expand(t, yr, ypr, y_full_.data(), yp_full_.data(), &discrete_);
  return y_full_.data();
}

void TransientRun::Setup() {
  std::vector<double> y0_full, yp0_full;
  InitialState(net_, o_, y0_full, yp0_full, &stats_);
  if (pseudo_) std::fill(yp0_full.begin(), yp0_full.end(), 0.0);
  if (!pseudo_) stats_.warnings = net_.TerminationWarnings(y0_full.data());
  // A network the reduction settles completely (a source, an orifice, a tank) has
  // nothing to integrate: keep it whole so IDA has its time axis. One it hardly shrinks
  // stays whole too: copying between the reduced and full vectors at every evaluation
  // would cost more than the few unknowns save (a 1e5-node chain: 2 of 100 002, 8 % slower).
  dae_.emplace(net_, o_.t0, y0_full, o_.reduce);
  const double removed = 1.0 - static_cast<double>(dae_->size()) / net_.size();
  if (o_.reduce && (dae_->size() == 0 || removed < kMinReducedShare)) dae_.emplace(net_, o_.t0, y0_full, false);
  n_ = dae_->size();
  stats_.unknowns = n_;
  stats_.nonzeros = dae_->nnz();
  stats_.eliminated = net_.size() - n_;
  stats_.settled = dae_->settled();
  y_full_.assign(net_.size(), 0.0);
  yp_full_.assign(net_.size(), 0.0);
  g_.assign(net_.num_modes(), 0.0);
  g2_.assign(net_.num_modes(), 0.0);
  crossed_.reset(new bool[std::max(1, net_.num_modes())]);
  for (auto* v : {&g_prev_, &g_now_, &g_mid_}) v->assign(net_.num_modes(), 1.0);
  crossed_now_.assign(net_.num_modes(), 0);
  burst_by_instance_.assign(net_.num_instances(), 0);
  released_until_.assign(net_.num_instances(), std::numeric_limits<double>::infinity());
  discrete_.modes = net_.InitialModes(o_.t0, y0_full.data(), yp0_full.data());
  ws_.emplace(*dae_);
  ws_->SetDiscrete(&discrete_);
  if (pseudo_) ws_->SetFrozenTime(o_.t0);
  y_ = ws_->NewVector(), yp_ = ws_->NewVector(), yout_ = ws_->NewVector(), ypout_ = ws_->NewVector();
  y2_ = ws_->NewVector(), yp2_ = ws_->NewVector(), id_ = ws_->NewVector();
  dae_->Reduce(y0_full.data(), N_VGetArrayPointer(y_));
  dae_->Reduce(yp0_full.data(), N_VGetArrayPointer(yp_));
  y_last_.assign(n_, 0.0);
  yp_last_.assign(n_, 0.0);
  if (sens_request_ != nullptr) {
    sens_ = std::make_unique<ForwardSensitivities>(*sens_request_, *sens_output_, *dae_, *ws_, discrete_);
    sens_->Start(o_.t0, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_), o_.init == InitMode::kSteady);
  }
  user_ = {&*ws_, sens_.get()};
  ida_.emplace(*ws_);
  ConfigureIda();
}

void TransientRun::ConfigureIda() {
  void* mem = ida_->get();
  const Ida& ida = *ida_;
  N_Vector atol = ws_->NewVector();
  for (int j = 0; j < n_; ++j) {
    N_VGetArrayPointer(atol)[j] = o_.atol * dae_->nominal()[j];
    N_VGetArrayPointer(id_)[j] = dae_->differential()[j];
  }
  Check(IDAInit(mem, IdaResidual, o_.t0, y_, yp_), "IDAInit", ida);
  Check(IDASetUserData(mem, &user_), "IDASetUserData", ida);
  if (sens_) {
    Check(IDASVtolerances(mem, o_.rtol, atol), "IDASVtolerances", ida);  // the sensitivities' tolerances derive from these
  } else {
    user_.rtol = o_.rtol;
    user_.atol = N_VGetArrayPointer(atol);
    Check(IDAWFtolerances(mem, IdaErrorWeights), "IDAWFtolerances", ida);
  }
  Check(IDASetLinearSolver(mem, ws_->klu(), ws_->matrix()), "IDASetLinearSolver", ida);
  Check(IDASetJacFn(mem, IdaJacobian), "IDASetJacFn", ida);
  Check(IDASetId(mem, id_), "IDASetId", ida);
  Check(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps", ida);
  if (o_.max_step > 0.0) Check(IDASetMaxStep(mem, o_.max_step), "IDASetMaxStep", ida);
  Check(IDASetMaxOrd(mem, MaxOrder()), "IDASetMaxOrd", ida);
  Check(IDASetNonlinConvCoef(mem, o_.newton_coefficient), "IDASetNonlinConvCoef", ida);
  // Consistent initial conditions after a jump (breakpoint, event, start from start values):
  // more Newton iterations and Jacobians than IDA's defaults (10, 4).
  Check(IDASetMaxNumItersIC(mem, 30), "IDASetMaxNumItersIC", ida);
  Check(IDASetMaxNumJacsIC(mem, 12), "IDASetMaxNumJacsIC", ida);
  Check(IDASetMaxNumStepsIC(mem, 10), "IDASetMaxNumStepsIC", ida);
  if (sens_) sens_->Attach(mem, &ida.error());
}

// Every restart of IDAS: the sensitivities restart with it from their current values.
void TransientRun::ReInit(double t) {
  Check(IDAReInit(ida_->get(), t, y_, yp_), "IDAReInit", *ida_);
  if (sens_) sens_->ReInit();
}

void TransientRun::ConsistentIC(double t, double t_next) {
  // Algebraic variables and y' after a jump of the inputs or modes, differential states kept.
  // IDACalcIC's Newton is damped by the step to tout1: a stiff jump (an event on a 10 GN/m
  // stop) may need a shorter one.
  double h = std::max(1e-9, std::min(1e-3 * (t_next - t), 1e-2 * o_.output_interval));
  int flag = IDACalcIC(ida_->get(), IDA_YA_YDP_INIT, t + h);
  // A line search that backtracks to nothing (many valves and contacts switching at one
  // instant: the standstill of a four-channel brake) gets the full Newton steps once.
  if (flag == IDA_LINESEARCH_FAIL) {
    ReInit(t);
    Check(IDASetLineSearchOffIC(ida_->get(), SUNTRUE), "IDASetLineSearchOffIC", *ida_);
    flag = IDACalcIC(ida_->get(), IDA_YA_YDP_INIT, t + h);
    Check(IDASetLineSearchOffIC(ida_->get(), SUNFALSE), "IDASetLineSearchOffIC", *ida_);
  }
  for (int retry = 0; (flag == IDA_CONV_FAIL || flag == IDA_LINESEARCH_FAIL) && retry < 3; ++retry) {
    h *= 1e-2;
    ReInit(t);
    flag = IDACalcIC(ida_->get(), IDA_YA_YDP_INIT, t + h);
  }
  std::string fallback;
  if (flag == IDA_CONV_FAIL || flag == IDA_LINESEARCH_FAIL) {
    const ConsistentInitResult r = ExactNewtonIC(t, t_next);
    if (r.converged) {
      ++stats_.exact_newton_inits;
      ReInit(t);
      flag = IDACalcIC(ida_->get(), IDA_YA_YDP_INIT, t + h);  // IDA's own tests, the sensitivities
      if (flag < 0 && !sens_) {  // Newton's values are consistent to its 1e-11
        ReInit(t);
        return;
      }
    }
    fallback = r.converged ? "; exact Newton converged in " + std::to_string(r.iterations) + " iterations"
                           : "; exact Newton: " + r.failure;
  }
  if (flag < 0) {
    if (sens_) sens_->RethrowCallbackFailure();
    throw core::SolverError(Describe("consistent initial conditions failed (" + FlagName(flag) + fallback + ")"));
  }
  Check(IDAGetConsistentIC(ida_->get(), y_, yp_), "IDAGetConsistentIC", *ida_);
  if (sens_) sens_->TakeConsistent();
}

// IDACalcIC's modified Newton gave up (its rate test stops a slow but sure Newton: an
// orifice's drop started on the laminar side of its square root). KINSOL's exact Newton
// with a line search from the same start, on a workspace of its own; y_, y'_ take its result.
ConsistentInitResult TransientRun::ExactNewtonIC(double t, double t_next) {
  SundialsWorkspace ws(*dae_);
  ws.SetDiscrete(&discrete_);
  const double time_scale = std::min(t_next - t, o_.output_interval);
  return SolveConsistentInit(ws, t, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_), N_VGetArrayPointer(id_),
                             dae_->nominal().data(), time_scale);
}

// IDACalcIC leaves y' of the algebraic variables as it was; IDA's first step
// predicts with it, and a wrong one (an input ramping from t) fails the error
// test. It is the difference quotient of a second consistent solve a moment later.
void TransientRun::AlgebraicDerivatives(double t, double t_next) {
  const double delta = std::min(1e-7 * (t_next - t), 1e-6 * o_.output_interval);
  const double* d = N_VGetArrayPointer(id_);
  double* a = N_VGetArrayPointer(y_);
  double* ap = N_VGetArrayPointer(yp_);
  double* b = N_VGetArrayPointer(y2_);
  bool any = false;
  for (int j = 0; j < n_; ++j) {
    b[j] = d[j] != 0.0 ? a[j] + delta * ap[j] : a[j];
    any |= d[j] == 0.0;
  }
  if (!any) return;
  void* mem = ida_->get();
  N_VScale(1.0, yp_, yp2_);
  Check(IDAReInit(mem, t + delta, y2_, yp2_), "IDAReInit", *ida_);
  if (sens_) sens_->ReInitAhead(delta, d);
  Check(IDACalcIC(mem, IDA_YA_YDP_INIT, t + 2.0 * delta), "IDACalcIC", *ida_);
  Check(IDAGetConsistentIC(mem, y2_, nullptr), "IDAGetConsistentIC", *ida_);
  for (int j = 0; j < n_; ++j) {
    if (d[j] == 0.0) ap[j] = (b[j] - a[j]) / delta;
  }
  if (sens_) sens_->AlgebraicDerivatives(delta, d);
  ReInit(t);
}

void TransientRun::Restart(double t, double t_next) {
  Accumulate();  // IDAReInit resets IDA's counters: add them up per segment
  ReInit(t);
  ConsistentIC(t, t_next);
  AlgebraicDerivatives(t, t_next);
  Check(IDASetStopTime(ida_->get(), t_next), "IDASetStopTime", *ida_);
  ++stats_.reinitialisations;
  GuardsNow(g_prev_.data());
}

void TransientRun::GuardsNow(double* g) {
  if (net_.num_modes() > 0) ws_->Guards(t_, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_), g);
}

// Root finding on the guards (a mode ends where its guard falls through zero): checked
// after every step on the step's end values, located by bisection on IDA's interpolant
// only when one fell, so a step costs one guard evaluation (IDA's own root finding
// interpolates at every step). On an event y_, yp_ and t_ are moved to the root.
bool TransientRun::CrossedGuard(double t_prev) {
  const int m = net_.num_modes();
  if (m == 0) return false;
  GuardsNow(g_now_.data());
  bool any = false;
  for (int k = 0; k < m; ++k) any |= g_prev_[k] > 0.0 && g_now_[k] < 0.0;
  if (!any) {
    std::swap(g_prev_, g_now_);
    return false;
  }
  double lo = t_prev, hi = t_;
  const double tol = 100.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t_), std::abs(hi - lo));
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    Check(IDAGetDky(ida_->get(), mid, 0, yout_), "IDAGetDky", *ida_);
    Check(IDAGetDky(ida_->get(), mid, 1, ypout_), "IDAGetDky", *ida_);
    ws_->Guards(mid, N_VGetArrayPointer(yout_), N_VGetArrayPointer(ypout_), g_mid_.data());
    bool fell = false;
    for (int k = 0; k < m; ++k) fell |= g_prev_[k] > 0.0 && g_mid_[k] < 0.0;
    if (fell) {
      hi = mid;
      std::swap(g_now_, g_mid_);
    } else {
      lo = mid;
    }
  }
  if (hi < t_) {
    Check(IDAGetDky(ida_->get(), hi, 0, y_), "IDAGetDky", *ida_);
    Check(IDAGetDky(ida_->get(), hi, 1, yp_), "IDAGetDky", *ida_);
    if (sens_) sens_->TakeAt(hi);
    t_ = hi;
  }
  for (int k = 0; k < m; ++k) crossed_now_[k] = g_prev_[k] > 0.0 && g_now_[k] < 0.0;
  return true;
}

// Modes whose guard is not positive and not rising at (t, y, y'): no longer valid.
// A guard at zero that rises (just flipped, or starting on the switching surface)
// is valid: IDA finds its next fall.
std::vector<char> TransientRun::InvalidModes(double t) {
  const int m = net_.num_modes();
  std::vector<char> invalid(m, 0);
  if (m == 0) return invalid;
  const double* y = N_VGetArrayPointer(y_);
  const double* yp = N_VGetArrayPointer(yp_);
  ws_->Guards(t, y, yp, g_.data());
  const double delta = 1e-7 * std::max(1e-3, o_.t_end - o_.t0);
  double* b = N_VGetArrayPointer(y2_);
  for (int j = 0; j < n_; ++j) b[j] = y[j] + delta * yp[j];
  ws_->Guards(t + delta, b, yp, g2_.data());
  for (int k = 0; k < m; ++k) {
    const double rate = (g2_[k] - g_[k]) / delta;
    const bool about_to_rise = rate > 0.0 && -g_[k] < 1e-2 * delta * rate;  // back above zero within 1e-9 span
    invalid[k] = (g_[k] < 0.0 && !about_to_rise) || (g_[k] == 0.0 && rate < 0.0);
  }
  return invalid;
}

void TransientRun::RecordEvents(double t, const std::vector<int>& changed, const std::vector<double>& before) {
  for (int k : changed) {
    events_.push_back({t, k, before[k], discrete_.modes[k]});
    if (events_.size() > kHistory) events_.pop_front();
    ++stats_.events;
  }
  if (burst_start_ < 0.0 || t - burst_start_ > kZenoWindow * Span()) {
    burst_start_ = t;
    burst_events_ = 0;
    std::fill(burst_by_instance_.begin(), burst_by_instance_.end(), 0);
  }
  burst_events_ += static_cast<int>(changed.size());
  for (int k : changed) ++burst_by_instance_[net_.mode_instance(k)];
  if (burst_events_ > kZenoEvents) Release(t);
}

// Chattering (a sliding regime: friction creeping at its capacity, a contact bouncing
// without end): the components that changed modes in the burst run on their free law
// for a dwell, then are held again (Rehold).
void TransientRun::Release(double t) {
  if (++releases_ > kMaxReleases) {
    throw core::SolverError(Describe("chattering: " + std::to_string(burst_events_) + " mode changes within " +
                                     std::to_string(t - burst_start_) + " s, " + std::to_string(kMaxReleases) +
                                     " times"));
  }
  const double until = t + kReleaseDwell * Span();
  for (int k = 0; k < net_.num_modes(); ++k) {
    const int i = net_.mode_instance(k);
    if (10 * burst_by_instance_[i] < burst_events_) continue;  // a bystander
    discrete_.modes[k] = std::numeric_limits<double>::quiet_NaN();
    released_until_[i] = until;
  }
  next_rehold_ = std::min(next_rehold_, until);
  ++stats_.releases;
  burst_start_ = -1.0;
}

void TransientRun::Rehold(double tb) {
  if (t_ < next_rehold_) return;
  const double* y = Full(t_, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_));
  const std::vector<double> fresh = net_.InitialModes(t_, y, yp_full_.data(), discrete_.LeftLimit(t_));
  for (int k = 0; k < net_.num_modes(); ++k) {
    if (t_ >= released_until_[net_.mode_instance(k)]) discrete_.modes[k] = fresh[k];
  }
  next_rehold_ = std::numeric_limits<double>::infinity();
  for (double& u : released_until_) {
    if (t_ >= u) u = std::numeric_limits<double>::infinity();
    next_rehold_ = std::min(next_rehold_, u);
  }
  Restart(t_, tb);
  Settle(t_, tb, InvalidModes(t_));
}

// Flips the crossed modes and re-initialises until every held mode is valid.
void TransientRun::Settle(double t, double t_next, std::vector<char> crossed) {
  for (int round = 0; round < kMaxSettleRounds; ++round) {
    if (std::none_of(crossed.begin(), crossed.end(), [](char c) { return c != 0; })) return;
    const double* y = Full(t, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_));
    const std::vector<double> before = discrete_.modes;
    for (size_t k = 0; k < crossed.size(); ++k) crossed_[k] = crossed[k] != 0;
    const std::vector<int> changed = net_.ApplyEvent(t, y, yp_full_.data(), crossed_.get(), discrete_);
    if (changed.empty()) {  // the components keep their modes: IDA restarts at the root all the same
      Restart(t, t_next);
      return;
    }
    RecordEvents(t, changed, before);
    if (o_.low_order_after_events > 0.0) LimitOrder(t + LowOrderDwell(o_));
    Restart(t, t_next);
    crossed = InvalidModes(t);
  }
  throw core::SolverError(Describe("no consistent mode: the modes kept flipping at t = " + std::to_string(t) + " s"));
}

void TransientRun::EmitUpTo(double t) {
  while (!pseudo_ && k_out_ < n_out_ && OutputTime(o_, k_out_) <= t + t_eps_) {
    const double to = std::min(OutputTime(o_, k_out_), t);
    Check(IDAGetDky(ida_->get(), to, 0, yout_), "IDAGetDky", *ida_);
    Check(IDAGetDky(ida_->get(), to, 1, ypout_), "IDAGetDky", *ida_);
    Emit(to, Full(to, N_VGetArrayPointer(yout_), N_VGetArrayPointer(ypout_)), true);
    ++k_out_;
  }
}

// y: the full state Full() expanded (its y' in yp_full_); interpolated: at an output time
// within the last step (else the current state, whose sensitivities are the current ones).
void TransientRun::Emit(double t, const double* y, bool interpolated) {
  if (sens_) {
    sens_->Emit(t, interpolated, y, yp_full_.data());
  } else {
    output_(t, y, yp_full_.data(), discrete_);
  }
}

// Once per point: back to the last accepted step, modes from its state, fresh
// consistent initial conditions.
void TransientRun::Recover(double tb, const std::string& why) {
  if (recovered_at_ == t_last_) throw core::SolverError(Describe(why + "; retried once from t = " +
                                                                  std::to_string(t_last_) + " s"));
  recovered_at_ = t_last_;
  ++stats_.recoveries;
  // The last accepted state is consistent with its modes: IDA starts afresh from it
  // (order 1, a new first step, then at most order 2 for a dwell, as after a stall);
  // modes it no longer satisfies are settled.
  std::copy(y_last_.begin(), y_last_.end(), N_VGetArrayPointer(y_));
  std::copy(yp_last_.begin(), yp_last_.end(), N_VGetArrayPointer(yp_));
  if (sens_) sens_->Restore();
  t_ = t_last_;
  ida_->ClearError();
  tiny_steps_ = 0;
  try {
    Accumulate();
    ReInit(t_);
    Check(IDASetStopTime(ida_->get(), tb), "IDASetStopTime", *ida_);
    LimitOrder(t_ + kReleaseDwell * Span());
    GuardsNow(g_prev_.data());
    Settle(t_, tb, InvalidModes(t_));
  } catch (const core::SolverError& e) {
    throw core::SolverError(std::string(e.what()) + "\n  while recovering from: " + why);
  }
}

void TransientRun::Snapshot() {
  std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, y_last_.begin());
  std::copy(N_VGetArrayPointer(yp_), N_VGetArrayPointer(yp_) + n_, yp_last_.begin());
  if (sens_) sens_->Snapshot();
  t_last_ = t_;
}

// One IDA step towards tb; false when the segment is done.
bool TransientRun::TakeStep(double tb) {
  void* mem = ida_->get();
  const int flag = IDASolve(mem, tb, &t_, y_, yp_, IDA_ONE_STEP);
  if (flag < 0 && sens_) sens_->RethrowCallbackFailure();
  if (flag >= 0 && sens_) sens_->TakeAt(t_);
  if (flag < 0) {
    Recover(tb, "IDA failed (" + FlagName(flag) + ")" + (ida_->error().empty() ? "" : ": " + ida_->error()));
    return t_ < tb - t_eps_;
  }
  double h_last = 0.0;
  IDAGetLastStep(mem, &h_last);
  steps_[step_count_++ % kHistory] = {t_, h_last};  // no allocation per step
  // IDA does not fail when its step collapses to round-off without an error-test or
  // convergence failure in one step: stop rather than spin.
  tiny_steps_ = std::abs(h_last) < 1e-13 * std::max(1.0, std::abs(t_)) ? tiny_steps_ + 1 : 0;
  if (tiny_steps_ > 1000) {
    Recover(tb, "the step size collapsed to " + std::to_string(h_last) + " s");
    return t_ < tb - t_eps_;
  }
  const bool event = CrossedGuard(std::max(t_last_, t_ - std::abs(h_last)));
  EmitUpTo(t_);
  if (progress_) progress_(t_);
  if (event) Settle(t_, tb, crossed_now_);
  Rehold(tb);
  WatchForStall(tb);
  Snapshot();
  if (pseudo_ && ++pseudo_steps_ > kPseudoMaxSteps) {
    throw core::SolverError(Describe("no rest within " + std::to_string(kPseudoMaxSteps) + " steps"));
  }
  if (pseudo_ && (AtRest() || pseudo_steps_ % kPolishEvery == 0) && Polish()) {
    rested_ = true;
    return false;
  }
  return t_ < tb - t_eps_;
}

// BDF of order 3-5 is not stable near the imaginary axis. A lightly damped oscillation
// (a contact without damping) next to a stiff, strongly nonlinear node (a turbulent
// orifice into a passage volume, whose Newton iteration cycles like Newton on sqrt)
// can hold IDA at steps of 1e-7 s with a convergence failure every other step for
// millions of steps. Detected per window of steps, such a stall is integrated at order
// <= 2 for a dwell (as long as a chattering release), then the order is free again.
void TransientRun::WatchForStall(double tb) {
  void* mem = ida_->get();
  if (low_order_until_ >= 0.0 && t_ >= low_order_until_) {
    low_order_until_ = -1.0;
    Check(IDASetMaxOrd(mem, MaxOrder()), "IDASetMaxOrd", *ida_);
  }
  long failures = 0;
  IDAGetNumNonlinSolvConvFails(mem, &failures);
  failures += stats_.convergence_failures;  // IDA's counter restarts at every IDAReInit (Accumulate)
  if (window_steps_ == 0) {
    window_failures0_ = failures;
    window_t0_ = t_;
  }
  if (++window_steps_ < kStallWindow) return;
  const bool stalled = failures - window_failures0_ > kStallFailureShare * kStallWindow &&
                       t_ - window_t0_ < kStallAdvance * Span();
  window_steps_ = 0;
  if (!stalled || low_order_until_ >= 0.0) return;
  ++stats_.low_order_dwells;
  LimitOrder(t_ + kReleaseDwell * Span());
  Restart(t_, tb);  // order 1 from the current state, its history forgotten
}

void TransientRun::LimitOrder(double until) {
  if (low_order_until_ < 0.0) Check(IDASetMaxOrd(ida_->get(), std::min(kLowOrder, MaxOrder())), "IDASetMaxOrd", *ida_);
  low_order_until_ = std::max(low_order_until_, until);
}

// Newton from the pseudo-transient's current state; on success that is the steady state.
bool TransientRun::Polish() {
  const double* full = Full(t_, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_));
  std::vector<double> y(full, full + net_.size());
  try {
    SolveSteadyState(net_, o_.t0, y);
  } catch (const core::SolverError&) {
    return false;
  }
  y_full_ = y;
  return true;
}

bool TransientRun::AtRest() const {
  const double elapsed = t_ - o_.t0;
  if (elapsed <= 0.0) return false;
  const double* yp = N_VGetArrayPointer(yp_);
  const double* differential = N_VGetArrayPointer(id_);
  for (int j = 0; j < n_; ++j) {
    if (differential[j] != 0.0 && std::abs(yp[j]) * elapsed > 1e-9 * dae_->nominal()[j]) return false;
  }
  return true;
}

void TransientRun::Integrate(double tb) {
  Check(IDASetStopTime(ida_->get(), tb), "IDASetStopTime", *ida_);
  while (TakeStep(tb)) {
  }
}

void TransientRun::Accumulate() {
  using Counter = int (*)(void*, long*);
  static const std::pair<Counter, long SolverStats::*> kCounters[] = {
      {IDAGetNumSteps, &SolverStats::steps},
      {IDAGetNumResEvals, &SolverStats::residual_evals},
      {IDAGetNumJacEvals, &SolverStats::jacobian_evals},
      {IDAGetNumLinSolvSetups, &SolverStats::factorizations},
      {IDAGetNumNonlinSolvIters, &SolverStats::nonlinear_iterations},
      {IDAGetNumErrTestFails, &SolverStats::error_test_failures},
      {IDAGetNumNonlinSolvConvFails, &SolverStats::convergence_failures}};
  for (const auto& [get, field] : kCounters) {
    long v = 0;
    get(ida_->get(), &v);
    stats_.*field += v;
  }
  if (sens_) stats_.sensitivity_residual_evals += sens_->ResidualEvals();
}

std::string TransientRun::Describe(const std::string& headline) const {
  std::ostringstream msg;
  msg << "IDA stopped at t = " << t_ << " s: " << headline;
  if (!ida_->error().empty()) msg << "\n  " << ida_->error();
  N_Vector weights = ws_->NewVector(), errors = ws_->NewVector();
  std::vector<double> werr(n_, 0.0);
  if (IDAGetErrWeights(ida_->get(), weights) == IDA_SUCCESS &&
      IDAGetEstLocalErrors(ida_->get(), errors) == IDA_SUCCESS) {
    for (int j = 0; j < n_; ++j) werr[j] = std::abs(N_VGetArrayPointer(weights)[j] * N_VGetArrayPointer(errors)[j]);
  }
  std::vector<int> order(n_);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return werr[a] > werr[b]; });
  msg << "\n  variables with the largest weighted local error:";
  for (int k = 0; k < std::min(n_, 5); ++k) {
    const int j = dae_->variables()[order[k]];
    msg << "\n    " << net_.variable_names()[j] << " (" << net_.variable_owners(j) << "): weighted error "
        << werr[order[k]];
  }
  msg << "\n  last steps (t, h):";
  for (long k = std::max(0L, step_count_ - kHistory); k < step_count_; ++k) {
    msg << " (" << std::setprecision(12) << steps_[k % kHistory].first << std::setprecision(6) << ", "
        << steps_[k % kHistory].second << ")";
  }
  msg << "\n  modes:";
  for (int k = 0; k < net_.num_modes(); ++k) msg << " " << net_.mode_name(k) << "=" << discrete_.modes[k];
  msg << "\n  last events:";
  for (const EventRecord& e : events_) {
    msg << "\n    t = " << e.t << " s: " << net_.mode_name(e.mode) << " " << e.from << " -> " << e.to;
  }
  return msg.str();
}

SolverStats TransientRun::Run() {
  const auto wall_start = std::chrono::steady_clock::now();
  Setup();
  const std::vector<double> breaks = pseudo_ ? std::vector<double>{} : net_.Breakpoints(o_.t0, o_.t_end);
  t_eps_ = 1e-12 * std::max(1.0, std::abs(o_.t_end));
  n_out_ = static_cast<long>(std::floor((o_.t_end - o_.t0) / o_.output_interval + 1e-9)) + 1;
  const bool end_extra = OutputTime(o_, n_out_ - 1) < o_.t_end - t_eps_;  // t_end not on the grid
  std::vector<double> ends;
  for (double b : breaks) {
    if (b > o_.t0 + t_eps_ && b < o_.t_end - t_eps_) ends.push_back(b);
  }
  ends.push_back(o_.t_end);
  t_ = t_last_ = o_.t0;
  if (o_.init == InitMode::kGiven || (!breaks.empty() && std::abs(breaks.front() - o_.t0) <= t_eps_)) {
    ConsistentIC(o_.t0, ends.front());
  }
  AlgebraicDerivatives(o_.t0, ends.front());
  Check(IDASetStopTime(ida_->get(), ends.front()), "IDASetStopTime", *ida_);
  Settle(o_.t0, ends.front(), InvalidModes(o_.t0));
  GuardsNow(g_prev_.data());
  Snapshot();
  Emit(o_.t0, Full(o_.t0, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_)), false);
  k_out_ = 1;
  for (size_t s = 0; s < ends.size(); ++s) {
    const bool is_break = s + 1 < ends.size();
    const double t_next = is_break ? ends[s + 1] : ends[s];
    discrete_.left_limit_at = is_break ? ends[s] : std::numeric_limits<double>::infinity();
    Integrate(ends[s]);
    if (!is_break || rested_) break;
    discrete_.left_limit_at = std::numeric_limits<double>::infinity();
    Restart(ends[s], t_next);
    Settle(ends[s], t_next, InvalidModes(ends[s]));
    Snapshot();
  }
  if (end_extra && !rested_) {
    Emit(o_.t_end, Full(o_.t_end, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_)), false);
  }
  Accumulate();
  stats_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return stats_;
}

// Newton on the branches the start values select, flipping the modes its solution
// leaves, until every held mode holds there (an active-set iteration: no kink inside a
// Newton solve, which is what makes a saturated PI loop or a valve at its limit fail).
bool ActiveSetSteadyState(const core::Network& net, double t0, std::vector<double>& y, const std::vector<double>& yp) {
  const int m = net.num_modes();
  if (m == 0) return false;  // nothing the free Newton did not already try
  core::Discrete d;
  d.modes = net.InitialModes(t0, y.data(), yp.data());
  std::vector<double> g(m);
  std::unique_ptr<bool[]> crossed(new bool[m]);
  for (int round = 0; round < kMaxSettleRounds; ++round) {
    try {
      SolveSteadyState(net, t0, y, {&d, false, &yp});
    } catch (const core::SolverError&) {
      return false;
    }
    net.Guards(t0, y.data(), yp.data(), d, g.data());
    bool any = false;
    for (int k = 0; k < m; ++k) any |= (crossed[k] = g[k] < 0.0);
    if (!any) return true;
    if (net.ApplyEvent(t0, y.data(), yp.data(), crossed.get(), d).empty()) return false;
  }
  return false;
}

// The network let go from its start values with the inputs frozen at t0 until Newton
// converges from its state (pseudo-transient continuation along the physical dynamics,
// events included): tried every 2000 steps and when it rests; the result is polished.
bool PseudoTransient(const core::Network& net, const SimulationOptions& options, std::vector<double>& y) {
  SimulationOptions o = options;
  o.init = InitMode::kGiven;
  o.reduce = false;
  o.rtol = std::max(options.rtol, 1e-6);
  o.t_end = options.t0 + 1e6;
  o.output_interval = 1e-3;  // the scale of the first steps; no output is written
  o.max_step = 0.0;
  const OutputFn none = [](double, const double*, const double*, const core::Discrete&) {};
  TransientRun run(net, o, none, nullptr);
  run.FreezeInputs();
  try {
    run.Run();
  } catch (const core::SolverError&) {
    return false;
  }
  if (!run.rested()) return false;
  y = run.final_state();
  return true;
}

}  // namespace

void InitialState(const core::Network& net, const SimulationOptions& options, std::vector<double>& y,
                  std::vector<double>& yp, SolverStats* stats) {
  const int n = net.size();
  y.assign(n, 0.0);
  yp.assign(n, 0.0);
  net.Start(y.data(), yp.data());  // y' of the start: zero, or the velocities of a steady motion
  if (options.init != InitMode::kSteady) return;
  const bool moving = std::any_of(yp.begin(), yp.end(), [](double v) { return v != 0.0; });
  const std::vector<double> start = y;
  try {
    const SteadyStateStats s = SolveSteadyState(net, options.t0, y, {nullptr, false, &yp});
    if (stats) stats->steady_iterations = s.iterations;
    return;
  } catch (const core::SolverError& newton) {
    // Newton from the start values failed: with uncapped steps, on held branches, else
    // let the network settle by itself (only a state of rest can), then polish.
    y = start;
    try {
      SolveSteadyState(net, options.t0, y, {nullptr, true, &yp});
      return;
    } catch (const core::SolverError&) {
    }
    y = start;
    if (ActiveSetSteadyState(net, options.t0, y, yp)) return;
    y = start;
    if (moving || !PseudoTransient(net, options, y)) throw;
    try {
      const SteadyStateStats s = SolveSteadyState(net, options.t0, y);
      if (stats) stats->steady_iterations = s.iterations;
    } catch (const core::SolverError& polish) {
      throw core::SolverError(std::string(newton.what()) +
                              "\n  the pseudo-transient continuation came to rest, but Newton did not converge "
                              "from there either: " + polish.what());
    }
  }
}

SolverStats Simulate(const core::Network& net, const SimulationOptions& options, const OutputFn& output,
                     const ProgressFn& progress) {
  Validate(options);
  TransientRun run(net, options, output, progress);
  return run.Run();
}

SolverStats SimulateWithSensitivities(const core::Network& net, const SimulationOptions& options,
                                      const SensitivityRequest& request, const SensitivityOutputFn& output) {
  Validate(options);
  SimulationOptions whole = options;
  whole.reduce = false;  // dy/dp of every unknown of the network is integrated
  const OutputFn unused = [](double, const double*, const double*, const core::Discrete&) {};
  TransientRun run(net, whole, unused, nullptr);
  run.WithSensitivities(request, output);
  return run.Run();
}

}  // namespace hydromech::solvers
