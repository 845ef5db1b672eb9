#include "solvers/sweep/sampling.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace hydromech::solvers::sweep {
namespace {

[[noreturn]] void Fail(const Axis& axis, const std::string& what) {
  throw std::invalid_argument("sweep axis '" + axis.name + "' (" + KindName(axis.kind) + "): " + what);
}

bool Finite(double x) { return std::isfinite(x); }

// (53 random bits + 1/2) / 2^53: a uniform number in (0, 1), the same on every platform.
double Unit53(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53; }

// A uniform integer in [0, n), n >= 1, by rejection (x % n would favour the small values).
std::uint64_t UniformIndex(std::mt19937_64& engine, std::uint64_t n) {
  const std::uint64_t reject_below = (0 - n) % n;  // 2^64 mod n
  std::uint64_t x = engine();
  while (x < reject_below) x = engine();
  return x % n;
}

void CheckShape(int runs, int dims, const char* what) {
  if (runs < 0 || dims < 0 || runs > kMaxRuns)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(runs) + " runs and " + std::to_string(dims) +
                                " dimensions (runs must be in 0.." + std::to_string(kMaxRuns) +
                                ", dimensions at least 0)");
}

// The level of u in [0, 1) among n levels: floor(u n), kept below n against rounding.
double LevelOf(const std::vector<double>& levels, double u) {
  const auto n = levels.size();
  const auto k = static_cast<std::size_t>(u * static_cast<double>(n));
  return levels[std::min(k, n - 1)];
}

// FromUnit with the levels of a discrete axis worked out once (empty for a continuous one).
double MapUnit(const Axis& axis, const std::vector<double>& levels, double u) {
  if (!(u >= 0.0 && u < 1.0)) Fail(axis, "the unit coordinate " + std::to_string(u) + " is outside [0, 1)");
  switch (axis.kind) {
    case Axis::Kind::kValues:
    case Axis::Kind::kLinear:
    case Axis::Kind::kLog:
      return LevelOf(levels, u);
    case Axis::Kind::kUniform:
      return axis.lo + u * (axis.hi - axis.lo);
    case Axis::Kind::kLogUniform:  // lo exactly at u = 0
      return std::clamp(axis.lo * std::exp(u * std::log(axis.hi / axis.lo)), axis.lo, axis.hi);
    case Axis::Kind::kNormal:
      if (u == 0.0) Fail(axis, "a normal axis needs a unit coordinate above 0");
      return axis.mean + axis.sd * NormalQuantile(u);
  }
  Fail(axis, "unknown kind");
}

std::vector<std::vector<double>> Grid(const std::vector<Axis>& axes) {
  std::vector<std::vector<double>> levels;
  long long total = 1;
  for (const Axis& axis : axes) {
    if (!axis.Discrete())
      Fail(axis, "a grid needs every axis discrete (listed values, a linear or a log range); sample a continuous "
                 "axis with random points, a Latin hypercube or Sobol' points");
    levels.push_back(axis.Levels());
    total *= static_cast<long long>(levels.back().size());
    if (total > kMaxRuns)
      throw std::invalid_argument("sweep grid: more than " + std::to_string(kMaxRuns) + " runs (up to axis '" +
                                  axis.name + "')");
  }
  std::vector<std::vector<double>> runs(static_cast<std::size_t>(total), std::vector<double>(axes.size()));
  for (long long r = 0; r < total; ++r) {
    long long rest = r;  // the run's index in mixed radix, the last axis the lowest digit
    for (std::size_t a = axes.size(); a-- > 0;) {
      const auto n = static_cast<long long>(levels[a].size());
      runs[r][a] = levels[a][rest % n];
      rest /= n;
    }
  }
  return runs;
}

}  // namespace

const char* KindName(Axis::Kind kind) {
  switch (kind) {
    case Axis::Kind::kValues: return "values";
    case Axis::Kind::kLinear: return "linear";
    case Axis::Kind::kLog: return "log";
    case Axis::Kind::kUniform: return "uniform";
    case Axis::Kind::kLogUniform: return "log-uniform";
    case Axis::Kind::kNormal: return "normal";
  }
  return "unknown";
}

void Axis::Validate() const {
  switch (kind) {
    case Kind::kValues:
      if (values.empty()) Fail(*this, "no values");
      if (!std::all_of(values.begin(), values.end(), Finite)) Fail(*this, "a value is not finite");
      return;
    case Kind::kLinear:
    case Kind::kLog:
      if (steps < 1) Fail(*this, "steps is " + std::to_string(steps) + ", must be at least 1");
      if (!Finite(lo) || !Finite(hi)) Fail(*this, "lo and hi must be finite");
      if (kind == Kind::kLog && !(lo > 0.0 && hi > 0.0)) Fail(*this, "lo and hi must be above 0");
      return;
    case Kind::kUniform:
    case Kind::kLogUniform:
      if (!Finite(lo) || !Finite(hi) || !(lo <= hi)) Fail(*this, "the bounds must be finite with lo <= hi");
      if (kind == Kind::kLogUniform && !(lo > 0.0)) Fail(*this, "the bounds must be above 0");
      return;
    case Kind::kNormal:
      if (!Finite(mean) || !Finite(sd) || sd < 0.0) Fail(*this, "mean and sd must be finite with sd >= 0");
      return;
  }
  Fail(*this, "unknown kind");
}

std::vector<double> Axis::Levels() const {
  if (!Discrete()) Fail(*this, "a continuous axis has no levels");
  Validate();
  if (kind == Kind::kValues) return values;
  std::vector<double> levels(static_cast<std::size_t>(steps));
  const bool log = kind == Kind::kLog;
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  for (int i = 0; i < steps; ++i) {
    const double x = steps == 1 ? a : a + (b - a) * i / (steps - 1);  // (b - a) i first: 0..1 in 11 steps hits 0.3
    levels[i] = log ? std::pow(10.0, x) : x;
  }
  levels.front() = lo;
  if (steps >= 2) levels.back() = hi;
  return levels;
}

double Axis::FromUnit(double u) const {
  Validate();
  return MapUnit(*this, Discrete() ? Levels() : std::vector<double>{}, u);
}

std::vector<std::vector<double>> Sample(const std::vector<Axis>& axes, const Design& design) {
  for (const Axis& axis : axes) axis.Validate();
  if (design.method == Method::kGrid) return Grid(axes);
  if (design.runs < 1 || design.runs > kMaxRuns)
    throw std::invalid_argument("sweep design: runs is " + std::to_string(design.runs) + ", must be in 1.." +
                                std::to_string(kMaxRuns));
  const int dims = static_cast<int>(axes.size());
  std::vector<std::vector<double>> points =
      design.method == Method::kRandom           ? UniformPoints(design.runs, dims, design.seed)
      : design.method == Method::kLatinHypercube ? LatinHypercube(design.runs, dims, design.seed)
                                                 : SobolPoints(design.runs, dims, design.seed);
  std::vector<std::vector<double>> levels;
  for (const Axis& axis : axes) levels.push_back(axis.Discrete() ? axis.Levels() : std::vector<double>{});
  for (auto& point : points)
    for (int a = 0; a < dims; ++a) point[a] = MapUnit(axes[a], levels[a], point[a]);
  return points;
}

std::vector<std::vector<double>> UniformPoints(int runs, int dims, std::uint64_t seed) {
  CheckShape(runs, dims, "UniformPoints");
  std::mt19937_64 engine(seed);
  std::vector<std::vector<double>> points(runs, std::vector<double>(dims));
  for (auto& point : points)
    for (double& u : point) u = Unit53(engine());
  return points;
}

std::vector<std::vector<double>> LatinHypercube(int runs, int dims, std::uint64_t seed) {
  CheckShape(runs, dims, "LatinHypercube");
  std::mt19937_64 engine(seed);
  std::vector<std::vector<double>> points(runs, std::vector<double>(dims));
  std::vector<int> strata(runs);
  for (int d = 0; d < dims; ++d) {
    for (int i = 0; i < runs; ++i) strata[i] = i;
    for (int i = runs - 1; i > 0; --i)  // Fisher-Yates: strata[i] from the first i + 1
      std::swap(strata[i], strata[UniformIndex(engine, static_cast<std::uint64_t>(i) + 1)]);
    for (int i = 0; i < runs; ++i) {
      const double top = std::nextafter((strata[i] + 1.0) / runs, 0.0);  // (j + U) / n may round up to (j + 1) / n
      points[i][d] = std::min((strata[i] + Unit53(engine())) / runs, top);
    }
  }
  return points;
}

namespace {

// Sobol' direction numbers: S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better
// two-dimensional projections", SIAM J. Sci. Comput. 30 (2008) 2635-2654, from their file
// new-joe-kuo-6.21201 (https://web.maths.unsw.edu.au/~fkuo/sobol/), dimensions 2 to 51.
// Dimension 1 is van der Corput (every m_i = 1) and has no row. A row is the file's
// `s a m_1 .. m_s`: the primitive polynomial x^s + a_1 x^(s-1) + .. + a_(s-1) x + 1 with
// a's bits a_1 (highest) .. a_(s-1), and the first s direction numbers m_i (odd, < 2^i);
// the comment is the row's d.
struct JoeKuoRow {
  int s;
  std::uint32_t a;
  std::uint32_t m[8];
};

constexpr JoeKuoRow kJoeKuo[] = {
    {1, 0, {1}},                              // d = 2
    {2, 1, {1, 3}},                           // d = 3
    {3, 1, {1, 3, 1}},                        // d = 4
    {3, 2, {1, 1, 1}},                        // d = 5
    {4, 1, {1, 1, 3, 3}},                     // d = 6
    {4, 4, {1, 3, 5, 13}},                    // d = 7
    {5, 2, {1, 1, 5, 5, 17}},                 // d = 8
    {5, 4, {1, 1, 5, 5, 5}},                  // d = 9
    {5, 7, {1, 1, 7, 11, 19}},                // d = 10
    {5, 11, {1, 1, 5, 1, 1}},                 // d = 11
    {5, 13, {1, 1, 1, 3, 11}},                // d = 12
    {5, 14, {1, 3, 5, 5, 31}},                // d = 13
    {6, 1, {1, 3, 3, 9, 7, 49}},              // d = 14
    {6, 13, {1, 1, 1, 15, 21, 21}},           // d = 15
    {6, 16, {1, 3, 1, 13, 27, 49}},           // d = 16
    {6, 19, {1, 1, 1, 15, 7, 5}},             // d = 17
    {6, 22, {1, 3, 1, 15, 13, 25}},           // d = 18
    {6, 25, {1, 1, 5, 5, 19, 61}},            // d = 19
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},       // d = 20
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},        // d = 21
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},         // d = 22
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},          // d = 23
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},       // d = 24
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},        // d = 25
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},       // d = 26
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},         // d = 27
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},         // d = 28
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},        // d = 29
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},        // d = 30
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},        // d = 31
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},        // d = 32
    {7, 50, {1, 3, 1, 3, 5, 53, 69}},         // d = 33
    {7, 55, {1, 1, 5, 5, 23, 33, 13}},        // d = 34
    {7, 56, {1, 1, 7, 7, 1, 61, 123}},        // d = 35
    {7, 59, {1, 1, 7, 9, 13, 61, 49}},        // d = 36
    {7, 62, {1, 3, 3, 5, 3, 55, 33}},         // d = 37
    {8, 14, {1, 3, 1, 15, 31, 13, 49, 245}},  // d = 38
    {8, 21, {1, 3, 5, 15, 31, 59, 63, 97}},   // d = 39
    {8, 22, {1, 3, 1, 11, 11, 11, 77, 249}},  // d = 40
    {8, 38, {1, 3, 1, 11, 27, 43, 71, 9}},    // d = 41
    {8, 47, {1, 1, 7, 15, 21, 11, 81, 45}},   // d = 42
    {8, 49, {1, 3, 7, 3, 25, 31, 65, 79}},    // d = 43
    {8, 50, {1, 3, 1, 1, 19, 11, 3, 205}},    // d = 44
    {8, 52, {1, 1, 5, 9, 19, 21, 29, 157}},   // d = 45
    {8, 56, {1, 3, 7, 11, 1, 33, 89, 185}},   // d = 46
    {8, 67, {1, 3, 3, 3, 15, 9, 79, 71}},     // d = 47
    {8, 70, {1, 3, 7, 11, 15, 39, 119, 27}},  // d = 48
    {8, 84, {1, 1, 3, 1, 11, 31, 97, 225}},   // d = 49
    {8, 97, {1, 1, 1, 3, 23, 43, 57, 177}},   // d = 50
    {8, 103, {1, 3, 7, 7, 17, 17, 37, 71}},   // d = 51
};
constexpr int kJoeKuoRows = static_cast<int>(sizeof(kJoeKuo) / sizeof(kJoeKuo[0]));

// Whether x^s + (a's bits) + 1 is primitive over GF(2): x has order 2^s - 1 modulo it.
constexpr bool Primitive(int s, std::uint32_t a) {
  const std::uint32_t p = (1u << s) | (a << 1) | 1u, period = (1u << s) - 1;
  std::uint32_t r = 1;  // x^k mod p
  for (std::uint32_t k = 1; k <= period; ++k) {
    r <<= 1;
    if (r & (1u << s)) r ^= p;
    if (r == 1) return k == period;
  }
  return false;
}

constexpr int PrimitiveCount(int s) {
  int count = 0;
  for (std::uint32_t a = 0; a < (1u << (s - 1)); ++a) count += Primitive(s, a);
  return count;
}

// A check of the transcription: every polynomial primitive, every m_i odd and below 2^i;
// the rows degree by degree from 1, each degree's in increasing a and complete (all its
// primitive polynomials, as in the file) but the last, which the table cuts short.
constexpr bool JoeKuoTableIsSound() {
  for (const JoeKuoRow& r : kJoeKuo) {
    if (r.s < 1 || r.s > 8 || r.a >= (1u << (r.s - 1)) || !Primitive(r.s, r.a)) return false;
    for (int i = 0; i < 8; ++i)  // m[i] is m_(i+1); zero past m_s
      if (i < r.s ? (r.m[i] % 2 == 0 || r.m[i] >= (2u << i)) : r.m[i] != 0) return false;
  }
  int first = 0;  // the first row of the current degree
  for (int row = 1; row < kJoeKuoRows; ++row) {
    const JoeKuoRow &before = kJoeKuo[row - 1], &r = kJoeKuo[row];
    if (r.s == before.s) {
      if (r.a <= before.a) return false;
      continue;
    }
    if (r.s != before.s + 1 || row - first != PrimitiveCount(before.s)) return false;
    first = row;
  }
  return kJoeKuo[0].s == 1;
}
static_assert(JoeKuoTableIsSound(), "the Joe & Kuo table is mistyped");

constexpr int kSobolBits = 64;  // direction numbers as 64-bit binary fractions: up to 2^64 points

// Dimension dim's (0-based) direction numbers v_1 .. v_64 as the bits of 0.v: the first s
// from m_i / 2^i, the rest by Sobol's recurrence on the primitive polynomial.
std::array<std::uint64_t, kSobolBits> DirectionNumbers(int dim) {
  std::array<std::uint64_t, kSobolBits> v{};
  if (dim == 0) {
    for (int i = 0; i < kSobolBits; ++i) v[i] = std::uint64_t{1} << (kSobolBits - 1 - i);
    return v;
  }
  const JoeKuoRow& row = kJoeKuo[dim - 1];
  const int s = row.s;
  for (int i = 0; i < kSobolBits; ++i) {
    if (i < s) {
      v[i] = std::uint64_t{row.m[i]} << (kSobolBits - 1 - i);
      continue;
    }
    v[i] = v[i - s] ^ (v[i - s] >> s);
    for (int k = 1; k < s; ++k)
      if ((row.a >> (s - 1 - k)) & 1u) v[i] ^= v[i - k];
  }
  return v;
}

}  // namespace

int SobolMaxDimensions() { return 1 + kJoeKuoRows; }

std::vector<std::vector<double>> SobolPoints(int runs, int dims, std::uint64_t seed) {
  CheckShape(runs, dims, "SobolPoints");
  if (dims > SobolMaxDimensions())
    throw std::invalid_argument("Sobol' points: " + std::to_string(dims) + " dimensions, at most " +
                                std::to_string(SobolMaxDimensions()) + " are supported (Joe & Kuo's table here)");
  std::vector<std::array<std::uint64_t, kSobolBits>> v;
  for (int d = 0; d < dims; ++d) v.push_back(DirectionNumbers(d));
  std::vector<std::uint64_t> x(dims, 0), shift(dims, 0);
  std::mt19937_64 engine(seed);
  if (seed != 0)
    for (auto& bits : shift) bits = engine();
  const std::uint64_t first = seed == 0 ? 1 : 0;  // plain: skip the point at the origin
  std::vector<std::vector<double>> points(runs, std::vector<double>(dims));
  for (std::uint64_t n = 0; n < first + static_cast<std::uint64_t>(runs); ++n) {
    if (n > 0) {
      const int c = std::countr_zero(n);  // gray(n - 1) and gray(n) differ in n's lowest set bit
      for (int d = 0; d < dims; ++d) x[d] ^= v[d][c];
    }
    if (n < first) continue;
    for (int d = 0; d < dims; ++d)  // plain: k / 2^m exactly (m <= 53); shifted: the middle of its 2^-53 cell
      points[n - first][d] = seed == 0 ? static_cast<double>(x[d] >> 11) * 0x1p-53 : Unit53(x[d] ^ shift[d]);
  }
  return points;
}

namespace {

// Acklam's rational approximation of the normal quantile for p in (0, 1/2] (relative
// error below 1.15e-9): a tail form below 0.02425, a central one above.
double AcklamQuantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

}  // namespace

double NormalQuantile(double p) {
  if (!(p >= 0.0 && p <= 1.0))
    throw std::invalid_argument("NormalQuantile: p = " + std::to_string(p) + " is outside [0, 1]");
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  if (p > 0.5) return -NormalQuantile(1.0 - p);  // 1 - p is exact here; the lower tail keeps its digits
  constexpr double kSqrtTwoPi = 2.5066282746310002;
  const double x = AcklamQuantile(p);
  // One Halley step on Phi(x) - p = 0, Phi(x) = erfc(-x / sqrt 2) / 2: the error cubes.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * kSqrtTwoPi * std::exp(0.5 * x * x);
  return std::isfinite(u) ? x - u / (1.0 + 0.5 * x * u) : x;  // u overflows only for a subnormal p
}

}  // namespace hydromech::solvers::sweep
