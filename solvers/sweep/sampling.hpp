#pragma once
// The sampling of a sweep (issue 13): which parameter values each run gets. An axis is one
// swept parameter, either discrete (listed values, a linear or a log grid) or continuous
// (uniform, log-uniform or normal); a design says how the runs cover the axes (the full
// grid, random points, a Latin hypercube or a Sobol' sequence). Every point set is
// reproducible from its seed on every platform and standard library: the engine is
// std::mt19937_64 (its output is fixed by the standard) and everything that turns its bits
// into numbers (uniforms, permutations, the normal quantile) is written here.
#include <cstdint>
#include <string>
#include <vector>

namespace hydromech::solvers::sweep {

/// One swept parameter; values in SI.
struct Axis {
  enum class Kind { kValues, kLinear, kLog, kUniform, kLogUniform, kNormal };
  std::string name;            // the override name ("PS", "valve.x0")
  Kind kind = Kind::kValues;
  std::vector<double> values;  // kValues: the listed values
  double lo = 0.0, hi = 0.0;   // kLinear/kLog: the first and last of `steps` points (either order);
                               // kUniform/kLogUniform: the bounds, lo <= hi (log: both > 0)
  int steps = 0;               // kLinear/kLog: >= 1 (1: lo alone)
  double mean = 0.0, sd = 0.0;  // kNormal: sd >= 0

  /// Throws std::invalid_argument naming the axis when its fields do not make an axis of
  /// its kind (no values, steps < 1, a log range through zero, a non-finite number, ...).
  void Validate() const;
  /// kValues, kLinear and kLog: the axes a grid can take.
  bool Discrete() const { return kind == Kind::kValues || kind == Kind::kLinear || kind == Kind::kLog; }
  /// The discrete levels: the values as listed, or the linear / log grid from lo to hi with
  /// both ends exact (a log grid steps evenly in log10: 1 to 100 in 3 steps is 1, 10, 100).
  /// Throws std::invalid_argument for a continuous or an invalid axis.
  std::vector<double> Levels() const;
  /// Maps u in [0, 1) to the axis: a discrete axis takes level floor(u n) of its n levels,
  /// uniform lo + u (hi - lo), log-uniform lo (hi / lo)^u (kept inside [lo, hi]), normal
  /// mean + sd NormalQuantile(u) (u must then be in (0, 1)). Throws std::invalid_argument
  /// for an invalid axis or u outside.
  double FromUnit(double u) const;
};

/// "values", "linear", "log", "uniform", "log-uniform" or "normal" (for messages).
const char* KindName(Axis::Kind kind);

enum class Method { kGrid, kRandom, kLatinHypercube, kSobol };

/// How the runs cover the axes. `runs` is the number of runs for every method but kGrid
/// (which has one run per grid point and ignores it); `seed` makes the points (Sobol: seed
/// 0 is the plain sequence, any other seed a random digital shift of it).
struct Design {
  Method method = Method::kGrid;
  int runs = 0;
  std::uint64_t seed = 1;
};

/// The most runs a design may ask for (a grid's product of levels included): a guard against
/// a spec that would exhaust memory.
constexpr long long kMaxRuns = 10'000'000;

/// The runs' parameter values [run][axis] in SI. kGrid: the full factorial of every axis's
/// Levels(), the last axis fastest (all axes must be discrete; no axes: one run). The other
/// methods: `runs` points of the unit hypercube (UniformPoints, LatinHypercube, SobolPoints
/// with the design's seed, dimension k for axis k) mapped by Axis::FromUnit. Throws
/// std::invalid_argument naming the axis for an invalid or (in a grid) continuous axis, and
/// for runs < 1 or more than kMaxRuns.
std::vector<std::vector<double>> Sample(const std::vector<Axis>& axes, const Design& design);

/// Independent uniform points [runs][dims] in (0, 1), drawn run after run, dimension after
/// dimension, from std::mt19937_64(seed): u = (53 random bits + 1/2) / 2^53.
std::vector<std::vector<double>> UniformPoints(int runs, int dims, std::uint64_t seed);

/// A Latin hypercube [runs][dims] in (0, 1): in every dimension each of the `runs` strata
/// [j / runs, (j + 1) / runs) holds exactly one point, uniform inside it. Per dimension in
/// turn, the engine (std::mt19937_64(seed)) first draws a Fisher-Yates permutation of the
/// strata, then the positions inside them.
std::vector<std::vector<double>> LatinHypercube(int runs, int dims, std::uint64_t seed);

/// The number of dimensions SobolPoints supports.
int SobolMaxDimensions();

/// Sobol' points [runs][dims] (Joe & Kuo's direction numbers, gray-code order). Seed 0: the
/// plain sequence from its second point (the first is all zeros), so the points are
/// k / 2^m, in (0, 1). Any other seed: the whole sequence from its first point under a
/// random digital shift (each dimension XORed with 64 bits drawn from std::mt19937_64(seed)),
/// so that the first 2^m points are a net like the plain sequence's, every point in (0, 1).
/// Throws std::invalid_argument for dims above SobolMaxDimensions().
std::vector<std::vector<double>> SobolPoints(int runs, int dims, std::uint64_t seed);

/// The standard normal quantile (inverse CDF) for p in (0, 1), |error| < 1e-13 (measured
/// below 1e-14 against mpmath) for every p from DBL_MIN: Acklam's rational approximation
/// refined by one Halley step on std::erfc (a subnormal p keeps Acklam's relative 1.2e-9);
/// the upper half is -NormalQuantile(1 - p), so both tails keep their digits. p = 0 gives
/// -inf, p = 1 +inf; throws std::invalid_argument outside [0, 1] and for NaN.
double NormalQuantile(double p);

}  // namespace hydromech::solvers::sweep
