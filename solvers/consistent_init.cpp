#include "solvers/consistent_init.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hydromech::solvers {

namespace {

// The unknowns z: y_j of the algebraic unknowns, y'_j of the differential ones.
struct InitData {
  const SundialsWorkspace* ws;
  double t;
  const double* id;
  std::vector<double> y, yp;  // the full arguments of F; the held parts as given
  SUNMatrix d_yp;             // F_y', whose differential columns replace F_y's
};

void Unpack(InitData& d, const double* z) {
  for (size_t j = 0; j < d.y.size(); ++j) (d.id[j] != 0.0 ? d.yp[j] : d.y[j]) = z[j];
}

int KinResidual(N_Vector z, N_Vector f, void* user) {
  auto* d = static_cast<InitData*>(user);
  Unpack(*d, N_VGetArrayPointer(z));
  double* fv = N_VGetArrayPointer(f);
  d->ws->Residual(d->t, d->y.data(), d->yp.data(), fv);
  for (sunindextype i = 0, n = N_VGetLength(f); i < n; ++i) {
    if (!std::isfinite(fv[i])) return 1;  // recoverable: the line search backs off
  }
  return 0;
}

// dF/dz: F_y's columns for the algebraic unknowns, F_y''s for the differential ones (the
// same pattern: both are filled on the model's).
void FillDz(InitData& d, const double* z, SUNMatrix J) {
  Unpack(d, z);
  d.ws->FillJacobian(J, d.t, d.y.data(), d.yp.data(), 1.0, 0.0);
  d.ws->FillJacobian(d.d_yp, d.t, d.y.data(), d.yp.data(), 0.0, 1.0);
  const sunindextype* cp = SUNSparseMatrix_IndexPointers(J);
  const double* from = SUNSparseMatrix_Data(d.d_yp);
  double* to = SUNSparseMatrix_Data(J);
  for (size_t j = 0; j < d.y.size(); ++j) {
    if (d.id[j] != 0.0) std::copy(from + cp[j], from + cp[j + 1], to + cp[j]);
  }
}

int KinJacobian(N_Vector z, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector) {
  FillDz(*static_cast<InitData*>(user), N_VGetArrayPointer(z), J);
  return 0;
}

// Each equation divided by its largest |dF_r/dz_j| z-nominal_j (as the steady state's rows).
void RowScales(InitData& d, const double* z, const double* znom, double* scale) {
  SUNMatrix J = SUNMatClone(d.ws->matrix());
  FillDz(d, z, J);
  const sunindextype* cp = SUNSparseMatrix_IndexPointers(J);
  const sunindextype* ri = SUNSparseMatrix_IndexValues(J);
  const double* v = SUNSparseMatrix_Data(J);
  const auto n = static_cast<sunindextype>(d.y.size());
  std::fill(scale, scale + n, 0.0);
  for (sunindextype j = 0; j < n; ++j) {
    for (auto k = cp[j]; k < cp[j + 1]; ++k) scale[ri[k]] = std::max(scale[ri[k]], std::abs(v[k]) * znom[j]);
  }
  for (sunindextype r = 0; r < n; ++r) scale[r] = scale[r] > 0.0 && std::isfinite(scale[r]) ? 1.0 / scale[r] : 1.0;
  SUNMatDestroy(J);
}

}  // namespace

ConsistentInitResult SolveConsistentInit(const SundialsWorkspace& ws, double t, double* y, double* yp,
                                         const double* id, const double* nominal, double time_scale) {
  const int n = ws.size();
  InitData data{&ws, t, id, std::vector<double>(y, y + n), std::vector<double>(yp, yp + n),
                SUNMatClone(ws.matrix())};
  N_Vector z = ws.NewVector(), zscale = ws.NewVector(), fscale = ws.NewVector();
  double* zv = N_VGetArrayPointer(z);
  std::vector<double> znom(n);
  for (int j = 0; j < n; ++j) {
    zv[j] = id[j] != 0.0 ? yp[j] : y[j];
    znom[j] = id[j] != 0.0 ? nominal[j] / time_scale : nominal[j];
    N_VGetArrayPointer(zscale)[j] = 1.0 / znom[j];
  }
  RowScales(data, zv, znom.data(), N_VGetArrayPointer(fscale));
  // The line search guards the steps (a start far off: a drop at 0), not KINSOL's cap.
  const ExactNewtonRun run =
      SolveExactNewton(ws, KinResidual, KinJacobian, &data, z, zscale, fscale, {.max_iterations = 200, .max_step = 1e12});
  ConsistentInitResult result;
  result.iterations = run.iterations;
  result.residual_norm = run.residual_norm;
  result.converged = run.converged;
  if (!result.converged) {
    result.failure = OwnedFlagName(KINGetReturnFlagName(run.flag)) + (run.error.empty() ? "" : ": " + run.error);
  }
  Unpack(data, zv);
  std::copy(data.y.begin(), data.y.end(), y);
  std::copy(data.yp.begin(), data.yp.end(), yp);
  SUNMatDestroy(data.d_yp);
  return result;
}

}  // namespace hydromech::solvers
