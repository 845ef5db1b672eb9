#include "components/hydraulic/line_math.hpp"

#include <cmath>
#include <numbers>

namespace hydromech::hydraulic::line {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

LineConstants LineConstants::Make(double L, double r, double rho, double nu, double beta) {
  LineConstants k;
  k.L = L;
  k.r = r;
  k.rho = rho;
  k.nu = nu;
  k.beta = beta;
  k.A = kPi * r * r;
  k.c = std::sqrt(beta / rho);
  k.T = L / k.c;
  k.Z0 = rho * k.c / k.A;
  k.C = k.A * L / beta;
  k.I = rho * L / k.A;
  k.R = 8.0 * rho * nu * L / (kPi * r * r * r * r);
  k.wv = nu / (r * r);
  k.Dn = nu * L / (k.c * r * r);
  return k;
}

std::vector<core::ParamDecl> LineParams(std::vector<core::ParamDecl> own) {
  std::vector<core::ParamDecl> p = {kLength, kDiameter, kRadius,        kDensity, kViscosity, kBulkModulus,
                                    kPRef,   kEWall,    kWallThickness, kP0,      kQ0};
  p.insert(p.end(), own.begin(), own.end());
  return p;
}

std::vector<core::Alternatives> LineAlternatives() {
  return {core::OneOf({{kDiameter.name}, {kRadius.name}}),
          core::OneOf({{kBulkModulus.name}, {kEWall.name, kWallThickness.name}}).Optional()};
}

LineConstants LineFromParameters(const core::Parameters& p) {
  const double r = p.Given(kDiameter) ? 0.5 * p.Get(kDiameter) : p.Get(kRadius);
  const core::Fluid& f = p.fluid();
  const double rho = p.GetOr(kDensity, f.rho);
  const double nu = p.GetOr(kViscosity, f.Mu() / f.rho);
  double beta = 0.0;
  if (p.Given(kBulkModulus)) {
    beta = p.Get(kBulkModulus);
  } else {
    beta = f.EffectiveBulkModulus(p.GetOr(kPRef, p.GetOr(kP0, 0.0)));
    if (p.Given(kEWall)) beta = 1.0 / (1.0 / beta + 2.0 * r / (p.Get(kEWall) * p.Get(kWallThickness)));
  }
  if (!(beta > 0.0) || !std::isfinite(beta)) p.Fail(kBulkModulus, "the effective bulk modulus must be positive");
  return LineConstants::Make(p.Get(kLength), r, rho, nu, beta);
}

Complex BesselNOfZ(Complex z, Complex* dN_dz) {
  const double az = std::abs(z);
  if (az <= 60.0) {
    // Backward recurrence of t_nu = I_nu / I_(nu-1): t_nu = 1 / (2 nu / z + t_(nu+1)).
    const int M = static_cast<int>(std::floor(az)) + 60;
    Complex t(0.0), t1(0.0), t2(0.0);
    for (int nu = M; nu >= 1; --nu) {
      t = 1.0 / (2.0 * nu / z + t);
      if (nu == 2) t2 = t;
      if (nu == 1) t1 = t;
    }
    const Complex N = 1.0 / (t1 * t2);
    if (dN_dz) *dN_dz = (1.0 - N) / t2 + 2.0 * N / z;
    return N;
  }
  // Asymptotic series (Hankel), for Re z > 0; N is even in z.
  const bool flip = z.real() < 0.0;
  const Complex w = flip ? -z : z;
  static constexpr double kC[] = {1.0, 2.0, 3.0, 3.75, 3.75, 2.109375, -2.8125, -14.501953125};
  const Complex iw = 1.0 / w;
  Complex N(0.0), dN(0.0), pw(1.0);
  for (int n = 0; n < 8; ++n) {
    N += kC[n] * pw;
    dN -= static_cast<double>(n) * kC[n] * pw * iw;
    pw *= iw;
  }
  if (dN_dz) *dN_dz = flip ? -dN : dN;
  return N;
}

Complex BesselN(Complex s_bar) { return BesselNOfZ(std::sqrt(s_bar)); }

Complex DissipativePole(double Omega) {
  const Complex j(0.0, 1.0);
  Complex z = (-1.0 + std::sqrt(4.0 * j * Omega - 3.0)) / 2.0;
  for (int it = 0; it < 60; ++it) {
    Complex dN;
    const Complex N = BesselNOfZ(z, &dN);
    const Complex z2 = z * z, z3 = z2 * z, z4 = z2 * z2;
    const Complex g = z4 * N + Omega * Omega;
    const Complex dg = 4.0 * z3 * N + z4 * dN;
    const Complex step = g / dg;
    z -= step;
    if (std::abs(step) <= 1e-15 * std::abs(z)) break;
  }
  Complex s = z * z;
  if (s.imag() < 0.0) s = std::conj(s);
  return s;
}

RLMatch MatchRL(double Omega) {
  RLMatch m;
  if (Omega < 8.0) {
    m.fallback = true;
    return m;
  }
  const Complex sp = DissipativePole(Omega);
  if (std::abs(sp.imag()) <= 1e-12 * std::abs(sp)) {
    m.fallback = true;
    return m;
  }
  const Complex W = -Omega * Omega - sp * (sp + 8.0);
  const Complex q = 8.0 * sp * sp / W;
  const double rho = sp.imag() / q.imag();
  const double a_bar = (rho * q - sp).real();
  if (!(rho > 0.0) || !(a_bar > 0.0) || !std::isfinite(rho) || !std::isfinite(a_bar)) {
    m.fallback = true;
    return m;
  }
  m.rho = rho;
  m.a_bar = a_bar;
  return m;
}

Form ParseForm(const core::Parameters& p, const core::TextParam& d) {
  const std::string& s = p.Get(d);
  if (s == "PQ") return Form::kPQ;
  if (s == "QP") return Form::kQP;
  if (s == "PP") return Form::kPP;
  if (s == "QQ") return Form::kQQ;
  throw core::InternalError(p.path() + ".params." + d.name + ": form \"" + s + "\" is not in the declaration's texts");
}

const char* FormName(Form f) {
  switch (f) {
    case Form::kPQ: return "PQ";
    case Form::kQP: return "QP";
    case Form::kPP: return "PP";
    case Form::kQQ: return "QQ";
  }
  return "?";
}

core::TextParam FormParam(const std::string& doc) {
  return core::Text("form", doc).Default("PQ").OneOf({"PQ", "QP", "PP", "QQ"});
}

Friction ParseFriction(const core::Parameters& p, const core::TextParam& d) {
  const std::string& s = p.Get(d);
  if (s == "lossless") return Friction::kLossless;
  if (s == "linear") return Friction::kLinear;
  if (s == "dissipative") return Friction::kDissipative;
  throw core::InternalError(p.path() + ".params." + d.name + ": friction \"" + s +
                            "\" is not in the declaration's texts");
}

const char* FrictionName(Friction f) {
  switch (f) {
    case Friction::kLossless: return "lossless";
    case Friction::kLinear: return "linear";
    case Friction::kDissipative: return "dissipative";
  }
  return "?";
}

Complex ExactLine::N(Complex s) const {
  switch (friction) {
    case Friction::kLossless: return 1.0;
    case Friction::kLinear: return 1.0 + 8.0 * k.wv / s;
    case Friction::kDissipative: return BesselN(s / k.wv);
  }
  return 1.0;
}

Complex ExactLine::Gamma2(Complex s) const { return s * k.T * s * k.T * N(s); }

Complex ExactLine::Gamma(Complex s) const { return std::sqrt(Gamma2(s)); }  // principal root: Re >= 0

Complex ExactLine::Zc(Complex s) const { return Gamma(s) / (s * k.C); }  // Gamma / Zc = s C exactly

Complex ExactLine::InvCosh(Complex s) const { return 1.0 / std::cosh(Gamma(s)); }

Complex ExactLine::TanhOverZc(Complex s) const { return std::tanh(Gamma(s)) / Zc(s); }

Complex ExactLine::ZcTanh(Complex s) const { return Zc(s) * std::tanh(Gamma(s)); }

double SumG(int N) {
  double g = 0.0;
  for (int k = 1; k <= N; ++k) g += 2.0 * (k % 2 == 1 ? 1.0 : -1.0) / ((k - 0.5) * kPi);
  return g;
}

double SumH(int N) {
  double h = 0.0;
  for (int k = 1; k <= N; ++k) h += 2.0 / (((k - 0.5) * kPi) * ((k - 0.5) * kPi));
  return h;
}

double SumHZ(int N) {
  double h = 0.0;
  for (int k = 1; k <= N; k += 2) h += 1.0 / (static_cast<double>(k) * k);
  return 8.0 / (kPi * kPi) * h;
}

double SumCY(int N) {
  double h = 0.0;
  for (int k = 1; k <= N; ++k) h += 1.0 / (static_cast<double>(k) * k);
  return 2.0 / (kPi * kPi) * h;
}

}  // namespace hydromech::hydraulic::line
