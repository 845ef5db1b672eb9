// The integrator's workspace (solvers/sundials_adapter.cpp): after IDA re-initialises the
// KLU linear solver (every breakpoint and event) the symbolic analysis of the fixed pattern
// is kept and the numeric factorisation starts afresh from the new values; its own vector
// operations give SUNDIALS' serial results bit for bit.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solvers/sundials_adapter.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

// Two volumes between two restrictions: four unknowns, a sparse Jacobian.
constexpr const char* kChain = R"({
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "components": {
    "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
    "r1": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "v1": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
    "r2": {"type": "hydraulic.LaminarRestriction", "params": {"G": 2e-11}},
    "v2": {"type": "hydraulic.Volume", "params": {"V": "2 L"}}
  },
  "connections": [["src.a", "r1.a"], ["r1.b", "v1.a", "r2.a"], ["r2.b", "v2.a"]]
})";

// Solves (dF/dy + alpha dF/dy') x = b through the workspace's solver and checks the residual
// of the solution against the matrix itself.
double SolveAndCheck(solvers::SundialsWorkspace& ws, double alpha, const std::vector<double>& y) {
  const int n = static_cast<int>(y.size());
  std::vector<double> yp(n, 0.0);
  ws.FillJacobian(ws.matrix(), 0.0, y.data(), yp.data(), 1.0, alpha);
  EXPECT_EQ(SUNLinSolSetup(ws.klu(), ws.matrix()), SUNLS_SUCCESS);
  N_Vector x = ws.NewVector(), b = ws.NewVector();
  for (int i = 0; i < n; ++i) N_VGetArrayPointer(b)[i] = 1.0 + i;
  EXPECT_EQ(SUNLinSolSolve(ws.klu(), ws.matrix(), x, b, 0.0), SUNLS_SUCCESS);
  N_Vector ax = ws.NewVector();
  SUNMatMatvec(ws.matrix(), x, ax);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(N_VGetArrayPointer(ax)[i] - (1.0 + i)));
  return worst;
}

TEST(SundialsWorkspace, ReinitialisationKeepsTheAnalysisAndFactorsTheNewValues) {
  const auto net = testing::Load(kChain);
  solvers::SundialsWorkspace ws(*net.network);
  const std::vector<double> y(net.network->size(), 1e6);
  ASSERT_EQ(SUNLinSolInitialize(ws.klu()), SUNLS_SUCCESS);
  EXPECT_LT(SolveAndCheck(ws, 1e3, y), 1e-9);
  sun_klu_symbolic* analysis = SUNLinSol_KLUGetSymbolic(ws.klu());
  ASSERT_NE(analysis, nullptr);
  analysis->est_flops = 42.0;  // a mark (informational only): a new analysis writes its own
  // What IDAReInit does; then a matrix with other values (a new step size): a stale
  // factorisation (the old pivots, or the old numbers) would solve the old system.
  ASSERT_EQ(SUNLinSolInitialize(ws.klu()), SUNLS_SUCCESS);
  EXPECT_LT(SolveAndCheck(ws, 1e9, y), 1e-9);
  EXPECT_EQ(SUNLinSol_KLUGetSymbolic(ws.klu())->est_flops, 42.0);
}

// A chain of n restrictions and volumes: n + 1 unknowns (not a multiple of the unrolling).
std::string ChainOf(int n) {
  std::string s = R"({"fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},)";
  s += R"("components": {"src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}})";
  std::string c = R"("connections": [["src.a", "r0.a"])";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    s += R"(, "r)" + k + R"(": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}})";
    s += R"(, "v)" + k + R"(": {"type": "hydraulic.Volume", "params": {"V": "1 L"}})";
    c += R"(, ["r)" + k + R"(.b", "v)" + k + ".a\"" + (i + 1 < n ? R"(, "r)" + std::to_string(i + 1) + ".a\"" : "") + "]";
  }
  return s + "}, " + c + "]}";
}

// The workspace's operations (through the N_Vector's table, as IDA calls them) against
// SUNDIALS' serial functions on copies of the same data, for the special coefficients
// SUNDIALS branches on and with the result in place of an operand.
TEST(SundialsWorkspace, VectorOperationsGiveSundialsResultsBitForBit) {
  const auto net = testing::Load(ChainOf(9));
  solvers::SundialsWorkspace ws(*net.network);
  const int n = net.network->size();
  ASSERT_NE(n % 4, 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const auto fresh = [&] {
    N_Vector v = ws.NewVector();
    for (int i = 0; i < n; ++i) NV_Ith_S(v, i) = u(rng);
    return v;
  };
  const auto copy = [&](N_Vector v) {
    N_Vector c = ws.NewVector();
    N_VScale_Serial(1.0, v, c);
    return c;
  };
  const auto expect_same = [&](N_Vector a, N_Vector b, const std::string& what) {
    for (int i = 0; i < n; ++i) ASSERT_EQ(NV_Ith_S(a, i), NV_Ith_S(b, i)) << what << ", element " << i;
  };
  const double coeffs[][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}, {2.5, 2.5}, {2.5, -2.5}, {0.3, 0.7},
                              {1, 0.7}, {0.3, 1}, {-1, 0.7}, {0.3, -1}, {0, 0.7}};
  for (const auto& ab : coeffs) {
    for (int alias = 0; alias < 3; ++alias) {  // z fresh, z = x, z = y
      const std::string what = "a " + std::to_string(ab[0]) + " b " + std::to_string(ab[1]) + " alias " +
                               std::to_string(alias);
      N_Vector x = fresh(), y = fresh(), z = fresh();
      N_Vector x2 = copy(x), y2 = copy(y), z2 = copy(z);
      N_VLinearSum(ab[0], x, ab[1], y, alias == 0 ? z : alias == 1 ? x : y);
      N_VLinearSum_Serial(ab[0], x2, ab[1], y2, alias == 0 ? z2 : alias == 1 ? x2 : y2);
      expect_same(alias == 0 ? z : alias == 1 ? x : y, alias == 0 ? z2 : alias == 1 ? x2 : y2, "LinearSum " + what);
      N_Vector xs[] = {fresh(), fresh()}, ys[] = {fresh(), fresh()}, zs[] = {fresh(), fresh()};
      N_Vector xs2[] = {copy(xs[0]), copy(xs[1])}, ys2[] = {copy(ys[0]), copy(ys[1])}, zs2[] = {copy(zs[0]), copy(zs[1])};
      N_Vector* out = alias == 0 ? zs : alias == 1 ? xs : ys;
      N_Vector* out2 = alias == 0 ? zs2 : alias == 1 ? xs2 : ys2;
      ASSERT_EQ(N_VLinearSumVectorArray(2, ab[0], xs, ab[1], ys, out), 0);
      ASSERT_EQ(N_VLinearSumVectorArray_Serial(2, ab[0], xs2, ab[1], ys2, out2), 0);
      for (int k = 0; k < 2; ++k) expect_same(out[k], out2[k], "LinearSumVectorArray " + what);
    }
    N_Vector x = fresh(), x2 = copy(x), z = fresh(), z2 = copy(z);
    N_VScale(ab[1], x, z);
    N_VScale_Serial(ab[1], x2, z2);
    expect_same(z, z2, "Scale");
  }
  for (int nvec = 1; nvec <= 6; ++nvec) {
    for (int in_place = 0; in_place < 2; ++in_place) {
      for (const double c0 : {1.0, -0.4}) {
        std::vector<double> c{c0};
        for (int k = 1; k < nvec; ++k) c.push_back(u(rng));
        std::vector<N_Vector> xs, xs2;
        for (int k = 0; k < nvec; ++k) xs.push_back(fresh()), xs2.push_back(copy(xs.back()));
        N_Vector z = in_place ? xs[0] : fresh(), z2 = in_place ? xs2[0] : copy(z);
        ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xs.data(), z), 0);
        ASSERT_EQ(N_VLinearCombination_Serial(nvec, c.data(), xs2.data(), z2), 0);
        expect_same(z, z2, "LinearCombination of " + std::to_string(nvec) + (in_place ? " in place" : ""));
      }
    }
    std::vector<double> a;
    std::vector<N_Vector> ys, ys2, zs, zs2;
    for (int k = 0; k < nvec; ++k) {
      a.push_back(u(rng));
      ys.push_back(fresh()), ys2.push_back(copy(ys.back()));
      zs.push_back(k % 2 ? ys.back() : fresh()), zs2.push_back(k % 2 ? ys2.back() : copy(zs.back()));
    }
    N_Vector x = fresh(), x2 = copy(x);
    ASSERT_EQ(N_VScaleAddMulti(nvec, a.data(), x, ys.data(), zs.data()), 0);
    ASSERT_EQ(N_VScaleAddMulti_Serial(nvec, a.data(), x2, ys2.data(), zs2.data()), 0);
    for (int k = 0; k < nvec; ++k) expect_same(zs[k], zs2[k], "ScaleAddMulti " + std::to_string(k));
  }
}

}  // namespace
}  // namespace hydromech
