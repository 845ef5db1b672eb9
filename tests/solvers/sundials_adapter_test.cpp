// The KLU linear solver of the integrator's workspace (solvers/sundials_adapter.cpp): after
// IDA re-initialises it (every breakpoint and event) the symbolic analysis of the fixed
// pattern is kept and the numeric factorisation starts afresh from the new values.
#include <gtest/gtest.h>

#include <sunlinsol/sunlinsol_klu.h>

#include <cmath>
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

}  // namespace
}  // namespace hydromech
