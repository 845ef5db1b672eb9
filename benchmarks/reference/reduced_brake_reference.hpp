#pragma once
// Hand-written reference implementation of the reduced brake system
// (docs/validation.md, thesis eq. 3.167 with the errata), used to
// validate the framework's netlist and as a performance baseline. No framework
// code: the five ODEs are typed out directly and integrated with SUNDIALS
// CVODE (BDF, Newton, dense direct linear solver).
//
// States (3.167): x1 spool position [-], x2 spool velocity [1/s], x3 brake
// pressure [Pa, gauge], x4 piston position [m] (0 applied, < 0 releasing,
// -L rear stop), x5 piston velocity [m/s].
#include <array>
#include <utility>
#include <vector>

namespace hydromech::reference {

/// Every parameter of the reduced system with its table default (SI, tables 4.1-4.6).
struct ReferenceParameters {
  // Fluid (table 4.1, section 2).
  double rho = 876.0;        // density [kg/m^3]
  double nu = 46e-6;         // kinematic viscosity [m^2/s]; mu = nu*rho
  double beta_l = 1.8e9;     // liquid bulk modulus [Pa]
  double R = 0.005;          // entrained air volume fraction at P0 (0.5 %, fitted) [-]
  double gamma = 1.4;        // polytropic exponent of the air [-]
  double P0 = 101325.0;      // atmospheric pressure [Pa]
  // Supply, tank, volume (table 4.1).
  double PS = 145e5;         // supply pressure [Pa, gauge]
  double PR = 0.0;           // tank pressure [Pa, gauge]
  double V0 = 4.44e-3;       // hydraulic volume at x = 0 [m^3]
  // Caliper half and stand (table 4.2).
  double m = 43.0;           // moving mass of one caliper half [kg]
  double L = 2e-3;           // stroke to the rear stop [m]
  double A = 74.6e-4;        // piston area [m^2]
  double F0 = 75.6e3;        // maximum clamping force at x = 0, p = 0 [N]
  int N = 4;                 // calipers (2N halves)
  double K = 10e9;           // rear stop stiffness [N/m]
  // Brake lining (table 4.3, 3.142). tau on fractional strain (erratum 5).
  double E0 = 0.01e9;        // initial modulus [Pa]
  double Emax = 0.15e9;      // asymptotic modulus [Pa]
  double tau = 0.08;         // strain constant [-]
  double wl = 0.300;         // lining width [m]
  double hl = 0.2025;        // lining height [m]
  double tl = 0.025;         // lining thickness [m]
  // Disc springs (table 4.4, 3.130-3.131).
  double E_s = 206e9;        // Young's modulus [Pa]
  double nu_s = 0.3;         // Poisson's ratio [-]
  double Do = 0.125;         // outer diameter [m]
  double Di = 0.064;         // inner diameter [m]
  double h0 = 2.6e-3;        // free cone height [m]
  double t_s = 8e-3;         // disc thickness [m]
  int Nd = 9;                // discs in series
  // Servo valve (table 4.6, section 5).
  double omega0 = 160.0;     // spool natural frequency [rad/s]
  double zeta = 0.6;         // spool damping ratio [-]
  double delta = 0.10;       // laminar flow coefficient (3.93) [-]
  double Cd = 0.63;          // discharge coefficient [-]
  double w = 14.3e-6;        // area gradient: area = w*x [m^2 per unit spool position]
  double x0 = 0.0165;        // minimum (leakage) opening [-]
  double PA_x0 = 0.82;       // ratio (PA(x0)-PR)/(PS-PR) with blocked ports (4.11), > 0.8
  double u0 = -0.02;         // input offset [-]
};

/// Preload (3.159): wl*hl*sigma(eps10) = F_stack(s20) = F0.
struct Preload {
  double eps10 = 0.0;  // lining strain at x = 0 [-]
  double s20 = 0.0;    // stack deflection at x = 0 [m]
};

/// The five states of (3.167).
struct ReferenceState {
  double x_spool = 0.0;  // x1 [-]
  double v_spool = 0.0;  // x2 [1/s]
  double p = 0.0;        // x3 [Pa]
  double x = 0.0;        // x4 [m]
  double v = 0.0;        // x5 [m/s]
};

using StateDerivative = std::array<double, 5>;
using StateJacobian = std::array<std::array<double, 5>, 5>;  // [row = equation][column = state]

/// Orifice areas of port A (section 5, erratum 1).
struct ValveAreas {
  double a_sa = 0.0;  // P -> A [m^2]
  double a_at = 0.0;  // A -> T [m^2]
};

/// The reduced model with its derived constants (k of 4.11, alpha of 3.131, preload).
/// Constructing it validates the parameters (throws core::InputError).
class ReducedBrakeModel {
 public:
  explicit ReducedBrakeModel(const ReferenceParameters& params);

  const ReferenceParameters& parameters() const { return params_; }
  const Preload& preload() const { return preload_; }
  double leakage_k() const { return k_leak_; }              // k (4.11)
  double disc_alpha() const { return alpha_; }              // alpha (3.131)
  double disc_coefficient() const { return disc_coeff_; }   // 4E t^4/((1-nu^2) alpha Do^2) [N]

  // Fluid.
  double EffectiveBulkModulus(double p) const;             // (3.49), p gauge
  double EffectiveBulkModulusDerivative(double p) const;   // d(3.49)/dp
  // Orifice (3.99) with Dh = sqrt(4A/pi): flow, d/d(dp), d/dA.
  double OrificeFlow(double area, double dp) const;
  double OrificeFlowDp(double area, double dp) const;
  double OrificeFlowDa(double area, double dp) const;
  // Servo valve, port A (section 5, 3.114).
  ValveAreas Areas(double spool) const;
  ValveAreas AreasDerivative(double spool) const;          // dA/dx of each path
  double ValveFlow(double spool, double p) const;          // Q = Q_SA - Q_AT
  // Mechanics of one caliper half (3.130-3.144).
  double LiningStress(double eps) const;                   // sigma (3.142)
  double LiningModulus(double eps) const;                  // d sigma/d eps (3.143)
  double LiningForce(double x) const;                      // F1 = wl*hl*sigma(eps10 + x/tl)
  double DiscForce(double s) const;                        // one disc (3.130)
  double DiscStiffness(double s) const;                    // dF/ds (3.134)
  double StackForce(double S) const { return DiscForce(S / params_.Nd); }
  double SpringForce(double x) const;                      // F2 = F_stack(s20 - x)
  double StopForce(double x) const;                        // F3 = max(0, -K (x + L))
  double PistonForce(double x, double p) const;            // -A p - F1 + F2 + F3 (3.144)

  // Steady state (all derivatives zero).
  double SteadyPressure(double spool) const;               // Q(spool, p) = 0, bisection on [PR, PS]
  double SteadyPosition(double p) const;                   // PistonForce(x, p) = 0
  ReferenceState SteadyState(double u) const;              // x1 = u + u0, x2 = x5 = 0

  /// Right-hand side of (3.167) with errata 1-2 (1/m in x5'), and its Jacobian.
  StateDerivative Derivatives(double u, const ReferenceState& s) const;
  StateJacobian Jacobian(const ReferenceState& s) const;

 private:
  ReferenceParameters params_;
  double mu_ = 0.0;         // dynamic viscosity nu*rho
  double k1_ = 0.0;         // 1/delta^2 (3.93)
  double k2_ = 0.0;         // 1/Cd^2
  double k_leak_ = 0.0;     // leakage coefficient (4.11)
  double alpha_ = 0.0;
  double disc_coeff_ = 0.0;
  double lining_area_ = 0.0;  // wl*hl
  double stand_area_ = 0.0;   // 2N*A
  Preload preload_;
};

/// Integrator options. atol_i = rtol * nominal_i. The nominals are the typical
/// magnitudes: spool 0.1 (operating range about -0.2..+0.1), spool velocity
/// 10 1/s (omega0 times a 0.06 step), pressure 1e5 Pa (1 bar; near-tank working
/// points are ~0.4 bar), piston position 1e-3 m (stroke 2 mm), piston velocity
/// 1e-3 m/s (release/apply speeds are ~1-5 mm/s).
struct ReferenceOptions {
  std::array<double, 5> nominal = {0.1, 10.0, 1e5, 1e-3, 1e-3};
  bool analytic_jacobian = true;   // false: CVODE's difference-quotient Jacobian
  long max_steps = 10'000'000;     // total step limit (throws core::SolverError beyond)
};

struct ReferenceResult {
  std::vector<double> t, x_spool, v_spool, p, x, v;
  long steps = 0;        // accepted steps, summed over all segments
  long rhs_evals = 0;    // RHS evaluations including those of a difference-quotient Jacobian
  long jac_evals = 0;
  long segments = 0;     // integration segments (1 + input discontinuities crossed)
  double wall_seconds = 0.0;  // integration wall time (setup and output included)
};

/// Value of a piecewise-constant input table (hold interpolation): the value of the
/// last point with t_i <= t; before the first point, the first value.
double HoldInput(const std::vector<std::pair<double, double>>& u_points, double t);

/// Integrates from the steady state of u(0) to t_end; output every output_interval
/// (plus t_end) by CVodeGetDky interpolation. CVODE stops exactly at every point of
/// the table where u changes and is reinitialised there. Throws core::InputError on
/// bad arguments and core::SolverError on integration failure.
ReferenceResult SimulateReference(const ReferenceParameters& params,
                                  const std::vector<std::pair<double, double>>& u_points,
                                  double t_end, double output_interval, double rtol,
                                  const ReferenceOptions& options = {});

// Convenience wrappers for tests.
double SteadyPressure(const ReferenceParameters& params, double spool);
double ValveFlow(const ReferenceParameters& params, double spool, double p);
Preload ComputePreload(const ReferenceParameters& params);

}  // namespace hydromech::reference
