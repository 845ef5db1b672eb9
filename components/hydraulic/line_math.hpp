#pragma once
// The mathematics of a hydraulic transmission line (docs/transmission-lines.md;
// derivation steps 1.1-1.7): line constants, the Bessel friction function N(s), the
// exact two-port, the exact dissipative modal poles and the per-mode R-L
// friction match. Used by hydraulic.ModalLine / hydraulic.LumpedLine and by the
// verification tests (the exact line is the reference).
#include <complex>
#include <string>
#include <vector>

#include "core/component.hpp"

namespace hydromech::hydraulic::line {

using Complex = std::complex<double>;

/// Constants of a line (1.1). Everything in SI.
struct LineConstants {
  double L = 0.0;     // length [m]
  double r = 0.0;     // inner radius [m]
  double rho = 0.0;   // density [kg/m^3]
  double nu = 0.0;    // kinematic viscosity [m^2/s]
  double beta = 0.0;  // effective bulk modulus (fluid and wall) [Pa]
  // Derived.
  double A = 0.0;   // flow area pi r^2
  double c = 0.0;   // speed of sound sqrt(beta/rho)
  double T = 0.0;   // one-way travel time L/c
  double Z0 = 0.0;  // characteristic impedance rho c / A
  double C = 0.0;   // capacitance A L / beta
  double I = 0.0;   // inertance rho L / A
  double R = 0.0;   // Hagen-Poiseuille resistance 8 rho nu L / (pi r^4)
  double wv = 0.0;  // viscous frequency nu / r^2
  double Dn = 0.0;  // dissipation number nu L / (c r^2)

  static LineConstants Make(double L, double r, double rho, double nu, double beta);
};

/// The geometry, fluid and wall parameters every line type declares (LineParams puts
/// them before a type's own); the core checks their bounds and the alternatives
/// (LineAlternatives): d or r, and beta or the thin wall (E_wall with e_wall) or neither.
inline const core::RealParam kLength = core::Real("L", "m", "line length").Positive();
inline const core::RealParam kDiameter = core::Real("d", "m", "inner diameter (or give r)").Positive().Optional();
inline const core::RealParam kRadius = core::Real("r", "m", "inner radius (alternative to d)").Positive().Optional();
inline const core::RealParam kDensity =
    core::Real("rho", "kg/m^3", "density (default: the netlist's fluid)").Positive().Optional();
inline const core::RealParam kViscosity =
    core::Real("nu", "m^2/s", "kinematic viscosity (default: the fluid's mu/rho at its temperature)")
        .Positive()
        .Optional();
inline const core::RealParam kBulkModulus =
    core::Real("beta", "Pa",
               "effective bulk modulus of the filled line, fluid and wall (overrides the fluid and E_wall)")
        .Positive()
        .Optional();
inline const core::RealParam kPRef =
    core::Real("p_ref", "Pa", "pressure at which the fluid's effective bulk modulus is taken (default p0, else 0)")
        .Optional();
inline const core::RealParam kEWall =
    core::Real("E_wall", "Pa", "Young's modulus of a thin wall: 1/beta = 1/beta_fluid + d/(E_wall e_wall)")
        .Positive()
        .Optional();
inline const core::RealParam kWallThickness =
    core::Real("e_wall", "m", "wall thickness (with E_wall)").Positive().Optional();
inline const core::RealParam kP0 =
    core::Real("p0", "Pa", "start pressure at a (init given; the line starts in steady flow q0)").Optional();
inline const core::RealParam kQ0 = core::Real("q0", "m^3/s", "start flow from a to b (init given)").Default(0.0);

/// The common parameters followed by a line type's own.
std::vector<core::ParamDecl> LineParams(std::vector<core::ParamDecl> own);
/// The alternatives of the common parameters: d or r; beta or (E_wall, e_wall), or neither.
std::vector<core::Alternatives> LineAlternatives();
/// Resolves the common parameters (netlist fluid or explicit values, thin-wall
/// compliance); an effective bulk modulus that is not positive names beta.
LineConstants LineFromParameters(const core::Parameters& p);

/// N(s_bar) = I0(z)/I2(z), z = sqrt(s_bar) (1.3.1): backward recurrence for |z| <= 60,
/// the asymptotic series beyond. s_bar = s r^2 / nu, s_bar != 0.
Complex BesselN(Complex s_bar);
/// N and dN/dz for the Bessel argument z itself (either sign of Re z; N is even in z).
Complex BesselNOfZ(Complex z, Complex* dN_dz = nullptr);

/// Exact dissipative pole s_bar_p of s_bar^2 N(s_bar) + Omega^2 = 0 (1.6.1), from the
/// closed form (1.6.2) refined by Newton (1.6.3); the upper-half-plane root, or for an
/// overdamped mode (Omega <~ 4) the dominant real root.
Complex DissipativePole(double Omega);

/// Per-mode parallel R-L friction match (1.7.3): Z_k(s) = s I + R + R_p s / (s + a),
/// R_p = rho R, a = a_bar omega_v, placing the mode's pole on the exact one.
struct RLMatch {
  double rho = 2.0;    // R_p / R
  double a_bar = 48.0; // a / omega_v
  bool fallback = false;  // the low-frequency Pade match (2, 48) was used
};
RLMatch MatchRL(double Omega);

/// The causality form of a line (1.8.3): PQ = mixed A (pressure-input a, flow-input b),
/// QP = mixed B (the mirror), PP = admittance Y (both pressure-input), QQ = impedance Z.
enum class Form { kPP, kQQ, kPQ, kQP };
/// The form named by the text parameter `d` (one of FormParam's texts: the core checked it).
Form ParseForm(const core::Parameters& p, const core::TextParam& d);
const char* FormName(Form f);
/// The declaration of a "form" parameter: default PQ, one of PQ, QP, PP, QQ.
core::TextParam FormParam(const std::string& doc);

/// The friction models of a line.
enum class Friction { kLossless, kLinear, kDissipative };
/// The friction model named by the text parameter `d` (lossless, linear or dissipative).
Friction ParseFriction(const core::Parameters& p, const core::TextParam& d);
const char* FrictionName(Friction f);

/// The exact line (1.3) at Laplace variable s != 0.
struct ExactLine {
  LineConstants k;
  Friction friction = Friction::kDissipative;

  Complex N(Complex s) const;       // series impedance factor: Z = s I N
  Complex Gamma2(Complex s) const;  // Gamma^2 = s C Z(s)
  Complex Gamma(Complex s) const;   // Re >= 0
  Complex Zc(Complex s) const;      // characteristic impedance sqrt(Z / (s C))
  /// Closed end at b (mixed form A with Q2 = 0): P2/P1 = 1/cosh Gamma.
  Complex InvCosh(Complex s) const;
  /// Q1/P1 with Q2 = 0: tanh Gamma / Zc.
  Complex TanhOverZc(Complex s) const;
  /// -P2/Q2 with P1 = 0: Zc tanh Gamma.
  Complex ZcTanh(Complex s) const;
};

/// Static-correction constants (1.5.3) of a truncation at N modes.
double SumG(int N);   // g_N  = sum 2 sigma_k / lambda_k
double SumH(int N);   // h_N  = sum 2 / lambda_k^2
double SumHZ(int N);  // hZ_N = (8/pi^2) sum_{k odd <= N} 1/k^2
double SumCY(int N);  // cY_N = (2/pi^2) sum 1/k^2

/// Darcy friction factor of a smooth pipe: 64/Re (laminar), Blasius 0.3164 Re^-1/4
/// (turbulent, Re >= 4000), a cubic blend in Re between 2000 and 4000 (value and slope
/// continuous). Written on the scalar type so a lumped line can use it in its residual.
template <typename T>
T FrictionFactorTimesRe(const T& re) {
  // Returns f_D * Re, which is 64 in the laminar range (finite at Re = 0).
  if (re <= 2000.0) return T(64.0);
  if (re >= 4000.0) return 0.3164 * pow(re, 0.75);
  // Hermite blend of g(Re) = f Re between (2000, 64, slope 0) and (4000, g4, g4').
  const double g4 = 0.3164 * std::pow(4000.0, 0.75);
  const double dg4 = 0.75 * 0.3164 * std::pow(4000.0, -0.25);
  const double h = 2000.0;
  const T u = (re - 2000.0) / h;
  const T h00 = (2.0 * u - 3.0) * u * u + 1.0;
  const T h01 = (3.0 - 2.0 * u) * u * u;
  const T h11 = (u - 1.0) * u * u;
  return h00 * 64.0 + h01 * g4 + h11 * (h * dg4);
}

}  // namespace hydromech::hydraulic::line
