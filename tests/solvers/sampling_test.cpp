// The sampling of a sweep (solvers/sweep/sampling.hpp): Sobol' points against the
// sequence's known values and its net property, Latin hypercube strata, reproducible
// uniforms, the normal quantile against high-precision values, and the designs' runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/sweep/sampling.hpp"

namespace hydromech {
namespace {

using solvers::sweep::Axis;
using solvers::sweep::Design;
using solvers::sweep::Method;
using Points = std::vector<std::vector<double>>;
using Kind = Axis::Kind;

// Column `dim` of the first `count` points.
std::vector<double> Column(const Points& points, int dim, std::size_t count) {
  std::vector<double> column;
  for (std::size_t i = 0; i < count; ++i) column.push_back(points[i][dim]);
  return column;
}

// How many of the values fall into each of the n intervals [j / n, (j + 1) / n).
std::vector<int> Strata(const std::vector<double>& values, int n) {
  std::vector<int> count(n, 0);
  for (double u : values) ++count[std::min(n - 1, static_cast<int>(u * n))];
  return count;
}

bool InOpenUnitCube(const Points& points) {
  for (const auto& point : points)
    for (double u : point)
      if (!(u > 0.0 && u < 1.0)) return false;
  return true;
}

double Mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / x.size();
}

double StandardDeviation(const std::vector<double>& x) {
  const double mean = Mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / (x.size() - 1));
}

Axis Values(const std::string& name, std::vector<double> values) {
  Axis axis;
  axis.name = name;
  axis.values = std::move(values);
  return axis;
}

Axis Range(const std::string& name, Kind kind, double lo, double hi, int steps = 0) {
  Axis axis;
  axis.name = name;
  axis.kind = kind;
  axis.lo = lo;
  axis.hi = hi;
  axis.steps = steps;
  return axis;
}

TEST(Sampling, SobolFirstPointsMatchJoeKuo) {
  // The plain sequence from its second point (scipy's Sobol(scramble=False) rows 1..8).
  const Points points = solvers::sweep::SobolPoints(8, 3, 0);
  EXPECT_EQ(Column(points, 0, 8), (std::vector<double>{0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125, 0.1875}));
  EXPECT_EQ(Column(points, 1, 8), (std::vector<double>{0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625, 0.3125}));
  EXPECT_EQ(Column(points, 2, 8), (std::vector<double>{0.5, 0.25, 0.75, 0.625, 0.125, 0.875, 0.375, 0.9375}));
}

TEST(Sampling, SobolDirectionNumbersMatchJoeKuoAndTheRecurrence) {
  // Point 2^i - 1 (gray code 2^(i-1)) is the direction number v_i = m_i / 2^i. The m_i of
  // each dimension: Joe & Kuo's m_1..m_s, then m_1..m_13 by Bratley and Fox's integer
  // recurrence m_i = 2 a_1 m_(i-1) ^ .. ^ 2^(s-1) a_(s-1) m_(i-s+1) ^ 2^s m_(i-s) ^ m_(i-s)
  // (worked out apart from the code, which steps 64-bit direction numbers).
  const int m[][13] = {
      {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},  // 1
      {1, 3, 5, 15, 17, 51, 85, 255, 257, 771, 1285, 3855, 4369},  // 2
      {1, 3, 3, 9, 29, 23, 71, 197, 209, 627, 1907, 1369, 4109},  // 3
      {1, 3, 1, 5, 31, 29, 81, 147, 433, 149, 719, 3693, 3841},  // 4
      {1, 1, 1, 11, 31, 55, 61, 157, 181, 191, 1291, 3851, 6993},  // 5
      {1, 1, 3, 3, 25, 9, 43, 251, 449, 449, 1347, 323, 5081},  // 6
      {1, 3, 5, 13, 11, 37, 31, 227, 381, 143, 241, 3889, 2255},  // 7
      {1, 1, 5, 5, 17, 9, 9, 45, 237, 633, 65, 1601, 5701},  // 8
      {1, 1, 5, 5, 5, 53, 53, 113, 113, 353, 1873, 785, 4885},  // 9
      {1, 1, 7, 11, 19, 37, 69, 91, 103, 871, 913, 1009, 6199},  // 10
      {1, 1, 5, 1, 1, 27, 79, 35, 175, 695, 1021, 2333, 2353},  // 11
      {1, 1, 1, 3, 11, 43, 75, 43, 425, 37, 1813, 1317, 2501},  // 12
      {1, 3, 5, 5, 31, 35, 113, 51, 31, 133, 1197, 1511, 6913},  // 13
      {1, 3, 3, 9, 7, 49, 33, 163, 483, 681, 2023, 2129, 7169},  // 14
      {1, 1, 1, 15, 21, 21, 77, 157, 61, 371, 1001, 2257, 1169},  // 15
      {1, 3, 1, 13, 27, 49, 35, 133, 331, 475, 1389, 1707, 1461},  // 16
      {1, 1, 1, 15, 7, 5, 123, 103, 287, 321, 1109, 255, 597},  // 17
      {1, 3, 1, 15, 13, 25, 27, 109, 131, 897, 1687, 2495, 413},  // 18
      {1, 1, 5, 5, 19, 61, 87, 187, 463, 599, 225, 3331, 7029},  // 19
      {1, 3, 7, 11, 23, 15, 103, 65, 67, 327, 75, 2135, 7759},  // 20
      {1, 3, 7, 13, 13, 15, 69, 81, 339, 887, 733, 925, 4799},  // 21
      {1, 1, 3, 13, 7, 35, 63, 113, 401, 19, 221, 2999, 2387},  // 22
      {1, 3, 5, 9, 1, 25, 53, 137, 331, 813, 193, 2777, 5617},  // 23
      {1, 3, 1, 13, 9, 35, 107, 57, 427, 201, 1429, 1825, 2683},  // 24
      {1, 3, 1, 5, 27, 61, 31, 149, 287, 245, 1945, 751, 5561},  // 25
      {1, 1, 5, 11, 19, 41, 61, 213, 5, 385, 655, 2183, 4485},  // 26
      {1, 3, 5, 3, 3, 13, 69, 157, 207, 521, 519, 1551, 4649},  // 27
      {1, 1, 7, 13, 1, 19, 1, 181, 109, 779, 161, 117, 895},  // 28
      {1, 3, 7, 5, 13, 19, 59, 247, 109, 861, 1087, 3827, 5237},  // 29
      {1, 1, 3, 9, 25, 29, 41, 3, 471, 445, 803, 3503, 755},  // 30
      {1, 3, 5, 13, 23, 1, 55, 151, 485, 951, 155, 1481, 7019},  // 31
      {1, 3, 7, 3, 13, 59, 17, 43, 109, 629, 849, 359, 2493},  // 32
      {1, 3, 1, 3, 5, 53, 69, 255, 265, 463, 153, 3115, 8039},  // 33
      {1, 1, 5, 5, 23, 33, 13, 175, 379, 895, 167, 1077, 6983},  // 34
      {1, 1, 7, 7, 1, 61, 123, 139, 403, 341, 825, 3903, 1679},  // 35
      {1, 1, 7, 9, 13, 61, 49, 223, 243, 885, 951, 719, 6647},  // 36
      {1, 3, 3, 5, 3, 55, 33, 55, 65, 965, 323, 2377, 4337},  // 37
      {1, 3, 1, 15, 31, 13, 49, 245, 337, 1011, 1137, 1343, 6383},  // 38
      {1, 3, 5, 15, 31, 59, 63, 97, 185, 923, 1773, 679, 4711},  // 39
      {1, 3, 1, 11, 11, 11, 77, 249, 121, 715, 1385, 931, 4403},  // 40
      {1, 3, 1, 11, 27, 43, 71, 9, 317, 647, 1621, 823, 4783},  // 41
      {1, 1, 7, 15, 21, 11, 81, 45, 437, 997, 1891, 43, 1961},  // 42
      {1, 3, 7, 3, 25, 31, 65, 79, 381, 951, 267, 2743, 3853},  // 43
      {1, 3, 1, 1, 19, 11, 3, 205, 277, 111, 2045, 2773, 3935},  // 44
      {1, 1, 5, 9, 19, 21, 29, 157, 253, 509, 185, 2741, 3519},  // 45
      {1, 3, 7, 11, 1, 33, 89, 185, 381, 319, 683, 3983, 5509},  // 46
      {1, 3, 3, 3, 15, 9, 79, 71, 207, 989, 1785, 2865, 3629},  // 47
      {1, 3, 7, 11, 15, 39, 119, 27, 407, 781, 1597, 81, 4365},  // 48
      {1, 1, 3, 1, 11, 31, 97, 225, 27, 863, 341, 3923, 4981},  // 49
      {1, 1, 1, 3, 23, 43, 57, 177, 7, 843, 1547, 2489, 2505},  // 50
      {1, 3, 7, 7, 17, 17, 37, 71, 443, 265, 1561, 1905, 3767},  // 51
  };
  const int dims = static_cast<int>(std::size(m));
  ASSERT_EQ(solvers::sweep::SobolMaxDimensions(), dims);
  const Points points = solvers::sweep::SobolPoints(8191, dims, 0);  // run r is point r + 1
  for (int d = 0; d < dims; ++d)
    for (int i = 1; i <= 13; ++i)
      EXPECT_EQ(points[(1 << i) - 2][d], std::ldexp(m[d][i - 1], -i)) << "dimension " << d + 1 << ", m_" << i;
  // Point 5461 (gray code 2^13 - 1) XORs the direction numbers 1 to 13 of every dimension.
  const int numerators[] = {8191, 4915, 4123, 5887, 3491, 3179, 737,  4795, 7819, 1401, 7831, 5955, 1283,
                            3559, 4031, 2783, 7335, 1127, 1439, 677,  3993, 7585, 4479, 7669, 3771, 3727,
                            6131, 8185, 4087, 7705, 8157, 4335, 157,  2777, 7597, 5133, 1399, 4285, 6325,
                            2809, 3613, 1387, 2311, 5833, 2409, 3327, 787,  2147, 1327, 6239, 2537};
  for (int d = 0; d < dims; ++d) EXPECT_EQ(points[5460][d], numerators[d] / 8192.0) << "dimension " << d + 1;
}

TEST(Sampling, SobolPrefixesAreNetsInEveryDimension) {
  const int dims = solvers::sweep::SobolMaxDimensions();
  ASSERT_GE(dims, 21);
  const Points plain = solvers::sweep::SobolPoints(1024, dims, 0);
  const Points shifted = solvers::sweep::SobolPoints(1024, dims, 7);
  EXPECT_TRUE(InOpenUnitCube(plain));
  EXPECT_TRUE(InOpenUnitCube(shifted));
  for (int k = 0; k <= 10; ++k) {
    const int n = 1 << k;
    for (int d = 0; d < dims; ++d) {
      // The plain points skip the origin: with it, the first 2^k are one per interval.
      std::vector<double> with_origin = Column(plain, d, n - 1);
      with_origin.push_back(0.0);
      EXPECT_EQ(Strata(with_origin, n), std::vector<int>(n, 1)) << "plain, dimension " << d + 1 << ", 2^" << k;
      EXPECT_EQ(Strata(Column(shifted, d, n), n), std::vector<int>(n, 1)) << "shifted, dimension " << d + 1;
    }
  }
}

TEST(Sampling, ShiftedSobolKeepsTheTwoDimensionalNetOfItsFirstDimensions) {
  // Dimensions 1 and 2 make a (0, m, 2)-net: 2^8 points, one in each box 2^-a by 2^-(8-a).
  const Points points = solvers::sweep::SobolPoints(256, 2, 12345);
  for (int a = 0; a <= 8; ++a) {
    std::set<int> boxes;
    for (const auto& p : points)
      boxes.insert(static_cast<int>(p[0] * (1 << a)) * 256 + static_cast<int>(p[1] * (1 << (8 - a))));
    EXPECT_EQ(boxes.size(), 256u) << "boxes 2^-" << a << " by 2^-" << 8 - a;
  }
}

TEST(Sampling, SobolMeanIsOneHalfAndTheSeedShiftsThePoints) {
  const int dims = solvers::sweep::SobolMaxDimensions();
  for (std::uint64_t seed : {0, 1, 99}) {
    const Points points = solvers::sweep::SobolPoints(1024, dims, seed);
    for (int d = 0; d < dims; ++d)
      EXPECT_NEAR(Mean(Column(points, d, 1024)), 0.5, 1e-3) << "seed " << seed << ", dimension " << d + 1;
  }
  EXPECT_EQ(solvers::sweep::SobolPoints(50, 5, 3), solvers::sweep::SobolPoints(50, 5, 3));
  EXPECT_NE(solvers::sweep::SobolPoints(50, 5, 3), solvers::sweep::SobolPoints(50, 5, 4));
  EXPECT_NE(solvers::sweep::SobolPoints(50, 5, 3), solvers::sweep::SobolPoints(50, 5, 0));
  EXPECT_THROW(solvers::sweep::SobolPoints(4, dims + 1, 0), std::invalid_argument);
}

TEST(Sampling, LatinHypercubeHasOnePointPerStratum) {
  const int runs = 97, dims = 6;
  const Points points = solvers::sweep::LatinHypercube(runs, dims, 2024);
  ASSERT_EQ(points.size(), static_cast<std::size_t>(runs));
  EXPECT_TRUE(InOpenUnitCube(points));
  for (int d = 0; d < dims; ++d)
    EXPECT_EQ(Strata(Column(points, d, runs), runs), std::vector<int>(runs, 1)) << "dimension " << d + 1;
  // The strata are permuted independently: no two dimensions share an order.
  for (int d = 1; d < dims; ++d) EXPECT_NE(Strata(Column(points, 0, 10), runs), Strata(Column(points, d, 10), runs));
  EXPECT_EQ(points, solvers::sweep::LatinHypercube(runs, dims, 2024));
  EXPECT_NE(points, solvers::sweep::LatinHypercube(runs, dims, 2025));
}

TEST(Sampling, UniformPointsAreReproducibleAndInsideTheUnitCube) {
  const Points points = solvers::sweep::UniformPoints(500, 4, 42);
  ASSERT_EQ(points.size(), 500u);
  ASSERT_EQ(points[0].size(), 4u);
  EXPECT_TRUE(InOpenUnitCube(points));
  EXPECT_EQ(points, solvers::sweep::UniformPoints(500, 4, 42));
  EXPECT_NE(points, solvers::sweep::UniformPoints(500, 4, 43));
  // The standard fixes std::mt19937_64's output (its first for the default seed 5489 is
  // 14514284786278117030); the point is its top 53 bits and a half, over 2^53.
  EXPECT_EQ(solvers::sweep::UniformPoints(1, 1, 5489)[0][0], ((14514284786278117030ull >> 11) + 0.5) / 0x1p53);
  EXPECT_NEAR(Mean(Column(points, 0, 500)), 0.5, 0.05);
}

TEST(Sampling, NormalQuantileMatchesHighPrecisionValues) {
  // The quantiles of the doubles nearest p, to 17 digits (mpmath, 40 digits).
  const struct {
    double p, x;
  } cases[] = {{0.975, 1.9599639845400539}, {0.5, 0.0},
               {1e-10, -6.3613409024040562}, {0.02425, -1.9729610513118848},
               {0.1, -1.2815515655446004},   {0.3, -0.52440051270804082},
               {0.7, 0.52440051270804066},   {0.9999, 3.7190164854557084},
               {0.025, -1.9599639845400542}, {1e-300, -37.047096299361199}};
  for (const auto& c : cases) EXPECT_NEAR(solvers::sweep::NormalQuantile(c.p), c.x, 1e-12) << "p = " << c.p;
  EXPECT_EQ(solvers::sweep::NormalQuantile(0.5), 0.0);
  EXPECT_EQ(solvers::sweep::NormalQuantile(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(solvers::sweep::NormalQuantile(1.0), std::numeric_limits<double>::infinity());
  EXPECT_THROW(solvers::sweep::NormalQuantile(1.5), std::invalid_argument);
  EXPECT_THROW(solvers::sweep::NormalQuantile(std::nan("")), std::invalid_argument);
}

TEST(Sampling, NormalQuantileInvertsTheCdfAndIsOdd) {
  // Both branches of Acklam's approximation and the Halley step, through the lower tail.
  for (double x = -37.0; x <= 0.0; x += 0.01) {
    const double p = 0.5 * std::erfc(-x / std::sqrt(2.0));
    EXPECT_NEAR(solvers::sweep::NormalQuantile(p), x, 1e-12 * std::max(1.0, std::abs(x))) << "x = " << x;
  }
  for (double p = 0.001; p < 1.0; p += 0.001)
    EXPECT_NEAR(solvers::sweep::NormalQuantile(p), -solvers::sweep::NormalQuantile(1.0 - p), 1e-13) << "p = " << p;
}

TEST(Sampling, GridIsTheFullFactorialLastAxisFastest) {
  const std::vector<Axis> axes = {Values("PS", {1.0, 2.0, 3.0}), Values("valve.x0", {10.0, 20.0})};
  const Points runs = solvers::sweep::Sample(axes, Design{});
  EXPECT_EQ(runs, (Points{{1, 10}, {1, 20}, {2, 10}, {2, 20}, {3, 10}, {3, 20}}));
  EXPECT_EQ(solvers::sweep::Sample({}, Design{}), Points(1));  // no axes: the one base run
}

TEST(Sampling, LinearAndLogLevelsHitTheirEnds) {
  EXPECT_EQ(Range("a", Kind::kLinear, 0.0, 1.0, 11).Levels()[3], 0.3);
  EXPECT_EQ(Range("a", Kind::kLinear, 100.0, 10.0, 4).Levels(), (std::vector<double>{100, 70, 40, 10}));
  EXPECT_EQ(Range("a", Kind::kLinear, 5.0, 9.0, 1).Levels(), std::vector<double>{5.0});
  const Axis listed = Values("PS", {7.0, 8.0, 9.0});  // u in [k / 3, (k + 1) / 3) takes level k
  EXPECT_EQ(listed.FromUnit(0.0), 7.0);
  EXPECT_EQ(listed.FromUnit(0.34), 8.0);
  EXPECT_EQ(listed.FromUnit(std::nextafter(1.0, 0.0)), 9.0);
  const std::vector<double> log = Range("b", Kind::kLog, 1.0, 100.0, 3).Levels();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.front(), 1.0);
  EXPECT_DOUBLE_EQ(log[1], 10.0);
  EXPECT_EQ(log.back(), 100.0);
  const std::vector<double> decades = Range("c", Kind::kLog, 1e-3, 1e3, 7).Levels();
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(decades[i], std::pow(10.0, i - 3));
  const Points runs =
      solvers::sweep::Sample({Range("a", Kind::kLinear, 0, 2, 3), Range("b", Kind::kLog, 1, 100, 3)}, Design{});
  ASSERT_EQ(runs.size(), 9u);
  EXPECT_EQ(runs[5], (std::vector<double>{1.0, 100.0}));
}

TEST(Sampling, ContinuousAxisInAGridIsAnError) {
  const std::vector<Axis> axes = {Values("PS", {1e7, 1.5e7}), Range("valve.x0", Kind::kUniform, 0.0, 1e-3)};
  try {
    solvers::sweep::Sample(axes, Design{});
    FAIL() << "a uniform axis in a grid was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'valve.x0'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("uniform"), std::string::npos) << e.what();
  }
  EXPECT_EQ(solvers::sweep::Sample(axes, Design{Method::kRandom, 5, 1}).size(), 5u);
}

TEST(Sampling, InvalidAxesAndDesignsAreErrors) {
  const auto rejects = [](const Axis& axis, Method method = Method::kGrid, int runs = 4) {
    try {
      solvers::sweep::Sample({axis}, Design{method, runs, 1});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find("'" + axis.name + "'") != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(rejects(Values("none", {})));
  EXPECT_TRUE(rejects(Values("nan", {1.0, std::nan("")})));
  EXPECT_TRUE(rejects(Range("steps", Kind::kLinear, 0, 1, 0)));
  EXPECT_TRUE(rejects(Range("log0", Kind::kLog, 0, 1, 3)));
  EXPECT_TRUE(rejects(Range("upside", Kind::kUniform, 2, 1), Method::kRandom));
  EXPECT_TRUE(rejects(Range("logneg", Kind::kLogUniform, -1, 1), Method::kSobol));
  Axis normal = Range("sd", Kind::kNormal, 0, 0);
  normal.sd = -1.0;
  EXPECT_TRUE(rejects(normal, Method::kLatinHypercube));
  EXPECT_FALSE(rejects(Values("fine", {1.0})));
  EXPECT_THROW(Range("steps", Kind::kLinear, 0, 1, 0).Levels(), std::invalid_argument);
  EXPECT_THROW(Values("none", {}).FromUnit(0.5), std::invalid_argument);
  EXPECT_THROW(solvers::sweep::Sample({Values("a", {1.0})}, Design{Method::kRandom, 0, 1}), std::invalid_argument);
  EXPECT_THROW(solvers::sweep::Sample({Range("a", Kind::kLinear, 0, 1, 5000), Range("b", Kind::kLinear, 0, 1, 5000)},
                                      Design{}),
               std::invalid_argument);  // 25 million runs
}

TEST(Sampling, NormalAxisInALatinHypercubeHasItsMeanAndSd) {
  Axis normal = Range("oil.nu", Kind::kNormal, 0, 0);
  normal.mean = 46e-6;
  normal.sd = 4e-6;
  const Points runs =
      solvers::sweep::Sample({Values("PS", {1, 2, 3}), normal}, Design{Method::kLatinHypercube, 2000, 5});
  ASSERT_EQ(runs.size(), 2000u);
  const std::vector<double> nu = Column(runs, 1, 2000);
  EXPECT_NEAR(Mean(nu), 46e-6, 0.05 * 46e-6);
  EXPECT_NEAR(StandardDeviation(nu), 4e-6, 0.05 * 4e-6);
  // The stratified normal is far closer than 5 %: its mean within 0.1 % and its sd within 1 %.
  EXPECT_NEAR(Mean(nu), 46e-6, 1e-3 * 46e-6);
  EXPECT_NEAR(StandardDeviation(nu), 4e-6, 1e-2 * 4e-6);
  // A discrete axis in a Latin hypercube takes its levels in equal shares (666 to 668 of 2000:
  // the strata holding 1/3 and 2/3 go either way).
  const std::vector<double> ps = Column(runs, 0, 2000);
  for (double level : {1.0, 2.0, 3.0}) EXPECT_NEAR(std::count(ps.begin(), ps.end(), level), 2000 / 3.0, 1.5);
}

TEST(Sampling, LogUniformAxisStaysInItsBoundsWithAUniformLog) {
  const Axis axis = Range("line.d", Kind::kLogUniform, 1e-3, 10.0);
  const Points runs = solvers::sweep::Sample({axis}, Design{Method::kRandom, 4000, 17});
  std::vector<int> decades(4, 0);
  for (const auto& run : runs) {
    ASSERT_GE(run[0], 1e-3);
    ASSERT_LE(run[0], 10.0);
    ++decades[std::min(3, static_cast<int>(std::floor(std::log10(run[0]) + 3.0)))];
  }
  for (int d = 0; d < 4; ++d) EXPECT_NEAR(decades[d], 1000, 100) << "decade " << d;  // 1000 +- 3.7 sigma
  EXPECT_EQ(axis.FromUnit(0.0), 1e-3);
  EXPECT_NEAR(axis.FromUnit(0.5), 0.1, 1e-15);
  EXPECT_THROW(axis.FromUnit(1.0), std::invalid_argument);
}

}  // namespace
}  // namespace hydromech
