#pragma once
// Forward-mode automatic differentiation with fixed-size dual numbers ("jets"):
// a value and N directional derivatives, no heap allocation. Components write
// their residual once as a template on the scalar type; the core evaluates it
// with double for F and with Dual<N> for columns of dF/dy + cj dF/dy'.
#include <array>
#include <cmath>

namespace hydromech::core {

template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals

  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }

  /// f(v) with derivative df: the chain rule for every elementary function.
  Dual Chain(double fv, double df) const {
    Dual r(fv);
    for (int i = 0; i < N; ++i) r.d[i] = df * d[i];
    return r;
  }

  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator-(const Dual& a) { return a.Chain(-a.v, -1.0); }
  friend Dual operator*(const Dual& a, const Dual& b) {
    Dual r(a.v * b.v);
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const double inv = 1.0 / b.v;
    Dual r(a.v * inv);
    for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * inv;
    return r;
  }
  friend Dual operator*(const Dual& a, double b) { return a.Chain(a.v * b, b); }
  friend Dual operator*(double b, const Dual& a) { return a.Chain(a.v * b, b); }
  friend Dual operator/(const Dual& a, double b) { return a.Chain(a.v / b, 1.0 / b); }
  friend Dual operator+(const Dual& a, double b) {
    Dual r = a;
    r.v += b;
    return r;
  }
  friend Dual operator+(double b, const Dual& a) { return a + b; }
  friend Dual operator-(const Dual& a, double b) { return a + (-b); }
  friend Dual operator-(double b, const Dual& a) { return (-a) + b; }

  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator<(const Dual& a, double b) { return a.v < b; }
  friend bool operator>(const Dual& a, double b) { return a.v > b; }
  friend bool operator<=(const Dual& a, double b) { return a.v <= b; }
  friend bool operator>=(const Dual& a, double b) { return a.v >= b; }
  friend bool operator<(double a, const Dual& b) { return a < b.v; }
  friend bool operator>(double a, const Dual& b) { return a > b.v; }
  friend bool operator<=(double a, const Dual& b) { return a <= b.v; }
  friend bool operator>=(double a, const Dual& b) { return a >= b.v; }

  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return a.Chain(s, s > 0.0 ? 0.5 / s : 0.0);
  }
  friend Dual exp(const Dual& a) {
    const double e = std::exp(a.v);
    return a.Chain(e, e);
  }
  friend Dual log(const Dual& a) { return a.Chain(std::log(a.v), 1.0 / a.v); }
  friend Dual pow(const Dual& a, double b) {
    const double p = std::pow(a.v, b);
    return a.Chain(p, b == 0.0 ? 0.0 : b * std::pow(a.v, b - 1.0));
  }
  friend Dual pow(const Dual& a, const Dual& b) { return exp(b * log(a)); }
  friend Dual abs(const Dual& a) { return a.v < 0.0 ? -a : a; }
  friend Dual fabs(const Dual& a) { return abs(a); }
  friend Dual sin(const Dual& a) { return a.Chain(std::sin(a.v), std::cos(a.v)); }
  friend Dual cos(const Dual& a) { return a.Chain(std::cos(a.v), -std::sin(a.v)); }
  friend Dual tanh(const Dual& a) {
    const double t = std::tanh(a.v);
    return a.Chain(t, 1.0 - t * t);
  }
  friend Dual atan(const Dual& a) { return a.Chain(std::atan(a.v), 1.0 / (1.0 + a.v * a.v)); }
};

template <typename T>
struct IsDual : std::false_type {};
template <int N>
struct IsDual<Dual<N>> : std::true_type {};

inline double Value(double x) { return x; }
template <int N>
double Value(const Dual<N>& x) {
  return x.v;
}

// Piecewise helpers written once for both scalar types.
template <typename T>
T Max(const T& a, const T& b) {
  return a < b ? b : a;
}
template <typename T>
T Min(const T& a, const T& b) {
  return a < b ? a : b;
}
template <typename T>
T Clamp(const T& x, double lo, double hi) {
  if (x < lo) return T(lo);
  if (x > hi) return T(hi);
  return x;
}
template <typename T>
double Sign(const T& x) {
  return Value(x) < 0.0 ? -1.0 : 1.0;
}

}  // namespace hydromech::core

namespace hydromech {
// Unqualified calls in component templates find these for double and, by
// argument-dependent lookup, the Dual overloads above.
using std::abs;
using std::atan;
using std::cos;
using std::exp;
using std::log;
using std::pow;
using std::sin;
using std::sqrt;
using std::tanh;
using core::Clamp;
using core::Max;
using core::Min;
using core::Sign;
using core::Value;
}  // namespace hydromech
