#include "solvers/linear_analysis.hpp"

extern "C" {
#include <klu.h>
}

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"

namespace hydromech::solvers {

namespace {

using Index = core::Network::Index;

/// Position of (row, col) in the CSC pattern, or -1.
Index Find(const DescriptorSystem& s, Index row, Index col) {
  const auto begin = s.row_index.begin() + s.col_ptr[col];
  const auto end = s.row_index.begin() + s.col_ptr[col + 1];
  const auto it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? it - s.row_index.begin() : -1;
}

/// Row scales making each row's largest entry (columns scaled by the nominal values) one.
std::vector<double> RowScales(const DescriptorSystem& s) {
  std::vector<double> ra(s.n, 0.0), re(s.n, 0.0);
  for (int j = 0; j < s.n; ++j) {
    for (Index k = s.col_ptr[j]; k < s.col_ptr[j + 1]; ++k) {
      const Index r = s.row_index[k];
      ra[r] = std::max(ra[r], std::abs(s.A[k]) * s.nominal[j]);
      re[r] = std::max(re[r], std::abs(s.E[k]) * s.nominal[j]);
    }
  }
  std::vector<double> scale(s.n);
  for (int r = 0; r < s.n; ++r) {
    const double m = ra[r] > 0.0 ? ra[r] : re[r];
    scale[r] = m > 0.0 && std::isfinite(m) ? 1.0 / m : 1.0;
  }
  return scale;
}

Pole MakePole(Complex p) {
  Pole q;
  q.p = p;
  const double mag = std::abs(p);
  q.f_n = mag / (2.0 * std::numbers::pi);
  q.zeta = mag > 0.0 ? -p.real() / mag : std::nan("");
  return q;
}

std::vector<Pole> Collect(const Eigen::VectorXcd& ev, double scale_ref) {
  std::vector<Pole> out;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    Complex p = ev[i];
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) continue;
    if (std::abs(p.imag()) <= 1e-12 * std::max(std::abs(p), scale_ref)) p = Complex(p.real(), 0.0);
    if (p.imag() < 0.0) continue;  // the conjugate of another
    out.push_back(MakePole(p));
  }
  std::sort(out.begin(), out.end(), [](const Pole& a, const Pole& b) {
    if (std::abs(a.p) != std::abs(b.p)) return std::abs(a.p) < std::abs(b.p);
    return a.p.imag() < b.p.imag();
  });
  return out;
}

}  // namespace

DescriptorSystem Linearize(const core::Network& net, double t, const std::vector<double>& y,
                           const std::vector<double>& yp) {
  DescriptorSystem s;
  s.n = net.size();
  s.t = t;
  s.y = y;
  s.yp = yp;
  s.col_ptr = net.col_ptr();
  s.row_index = net.row_index();
  s.nominal = net.nominal();
  s.E.resize(net.nnz());
  s.A.resize(net.nnz());
  net.Jacobian(t, y.data(), yp.data(), 0.0, 1.0, s.E.data());
  net.Jacobian(t, y.data(), yp.data(), 1.0, 0.0, s.A.data());
  for (double& v : s.A) v = -v;
  for (size_t k = 0; k < s.A.size(); ++k) {
    if (!std::isfinite(s.A[k]) || !std::isfinite(s.E[k])) {
      throw core::SolverError("linearisation: the Jacobian is not finite at the operating point (t = " +
                              std::to_string(t) + " s)");
    }
  }
  return s;
}

void OperatingPoint(const core::Network& net, const SimulationOptions& options, double at_time, double& t,
                    std::vector<double>& y, std::vector<double>& yp) {
  if (at_time < 0.0 || at_time == options.t0) {
    SimulationOptions o = options;
    if (at_time < 0.0) o.init = InitMode::kSteady;
    InitialState(net, o, y, yp);
    t = options.t0;
    return;
  }
  if (at_time < options.t0) throw core::InputError("--at: " + std::to_string(at_time) + " s is before t0");
  SimulationOptions o = options;
  o.t_end = at_time;
  o.output_interval = at_time - options.t0;
  bool got = false;
  Simulate(net, o, [&](double tt, const double* yy, const double* yyp, const core::Discrete&) {
    if (std::abs(tt - at_time) <= 1e-12 * std::max(1.0, std::abs(at_time))) {
      y.assign(yy, yy + net.size());
      yp.assign(yyp, yyp + net.size());
      got = true;
    }
  });
  if (!got) throw core::SolverError("the simulation did not reach t = " + std::to_string(at_time) + " s");
  t = at_time;
}

bool SignalInputColumn(const core::Network& net, const std::string& name, const DescriptorSystem& sys,
                       std::vector<double>& b) {
  core::Network::Probe probe{};
  try {
    probe = net.FindProbe(name);
  } catch (const core::InputError&) {
    return false;
  }
  if (probe.kind != core::Network::Probe::kVariable) return false;
  const int j = probe.index;
  bool signal = false;
  for (int i = 0; i < net.num_instances() && !signal; ++i) {
    const core::ComponentBase& c = net.component(i);
    for (int p = 0; p < c.num_ports(); ++p) {
      if (c.declaration().ports[p].domain == core::Domain::kSignalOut && net.LocalVariable(i, p) == j) signal = true;
    }
  }
  if (!signal) return false;
  // The producer's output equation G(y_sig, ...) = 0 (row j) becomes G(y_sig - u, ...) = 0:
  // B = -dF/du = dG/dy_sig.
  const Index pos = Find(sys, j, j);
  b.assign(sys.n, 0.0);
  if (pos >= 0) b[j] = -sys.A[pos];
  if (b[j] == 0.0) throw core::InputError("input '" + name + "': its producer's equation does not depend on it");
  return true;
}

void OutputRow(const core::Network& net, const core::Network::Probe& probe, const DescriptorSystem& sys, double scale,
               std::vector<double>& c, std::vector<double>& c_dot) {
  c.assign(sys.n, 0.0);
  c_dot.assign(sys.n, 0.0);
  switch (probe.kind) {
    case core::Network::Probe::kVariable: c[probe.index] = scale; return;
    case core::Network::Probe::kDerivative: c_dot[probe.index] = scale; return;
    case core::Network::Probe::kThrough: break;
  }
  // A through value: count x the component's through slot; its local derivatives by AD.
  const int i = probe.index;
  const core::ComponentBase& comp = net.component(i);
  const int nl = comp.num_locals();
  std::vector<double> ly(nl, 0.0), lyp(nl, 0.0);
  for (int k = 0; k < nl; ++k) {
    const int j = net.LocalVariable(i, k);
    if (j >= 0) {
      ly[k] = sys.y[j];
      lyp[k] = sys.yp[j];
    }
  }
  std::vector<core::Jet> work(2 * static_cast<size_t>(nl)), f(nl);
  std::vector<double> dy(static_cast<size_t>(nl) * nl), dyp(dy.size());
  comp.LocalJacobians(sys.t, false, nullptr, ly.data(), lyp.data(), dy.data(), dyp.data(), work.data(), f.data());
  const double w = scale * net.count(i);
  const size_t row = static_cast<size_t>(probe.port) * nl;
  for (int k = 0; k < nl; ++k) {
    const int j = net.LocalVariable(i, k);
    if (j >= 0) c[j] += w * dy[row + k], c_dot[j] += w * dyp[row + k];
  }
}

std::vector<Pole> Poles(const DescriptorSystem& s) {
  const int n = s.n;
  if (n == 0) return {};
  const std::vector<double> rs = RowScales(s);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, n), A = Eigen::MatrixXd::Zero(n, n);
  double amax = 0.0;
  for (int j = 0; j < n; ++j) {
    for (Index k = s.col_ptr[j]; k < s.col_ptr[j + 1]; ++k) {
      const Index r = s.row_index[k];
      E(r, j) = rs[r] * s.E[k] * s.nominal[j];
      A(r, j) = rs[r] * s.A[k] * s.nominal[j];
      amax = std::max(amax, std::abs(A(r, j)));
    }
  }
  std::vector<int> d, a;
  for (int j = 0; j < n; ++j) (E.col(j).cwiseAbs().maxCoeff() > 0.0 ? d : a).push_back(j);
  const int nd = static_cast<int>(d.size()), na = static_cast<int>(a.size());
  if (nd == 0) return {};
  Eigen::MatrixXd Ed(n, nd), Ad(n, nd), Aa(n, na);
  for (int k = 0; k < nd; ++k) {
    Ed.col(k) = E.col(d[k]);
    Ad.col(k) = A.col(d[k]);
  }
  for (int k = 0; k < na; ++k) Aa.col(k) = A.col(a[k]);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ed);
  qr.setThreshold(1e-12);
  bool reduced = qr.rank() == nd;
  Eigen::MatrixXd M;
  if (reduced) {
    // Q^T E = [R P^T; 0]: top rows R P^T x_d' = A1d x_d + A1a x_a, bottom 0 = A2d x_d + A2a x_a.
    const Eigen::MatrixXd QtAd = qr.householderQ().adjoint() * Ad;
    Eigen::MatrixXd top = QtAd.topRows(nd);
    if (na > 0) {  // (Q^T applied to a matrix without columns is undefined behaviour in Eigen)
      const Eigen::MatrixXd QtAa = qr.householderQ().adjoint() * Aa;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(QtAa.bottomRows(na));
      lu.setThreshold(1e-12);
      if (lu.rank() < na) {
        reduced = false;
      } else {
        top -= QtAa.topRows(nd) * lu.solve(QtAd.bottomRows(na));
      }
    }
    if (reduced) {
      // z = P^T x_d: z' = R^-1 top P z.
      const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(nd, nd).triangularView<Eigen::Upper>();
      M = R.triangularView<Eigen::Upper>().solve(top * qr.colsPermutation());
    }
  }
  if (reduced) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
    if (es.info() != Eigen::Success) throw core::SolverError("poles: the eigenvalue iteration did not converge");
    return Collect(es.eigenvalues(), 0.0);
  }
  // Rank-deficient E or a singular algebraic block: the generalised eigenproblem.
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(A, E, false);
  if (ges.info() != Eigen::Success) throw core::SolverError("poles: the QZ iteration did not converge");
  const Eigen::VectorXcd alpha = ges.alphas();
  const Eigen::VectorXd beta = ges.betas();
  std::vector<Complex> finite;
  for (Eigen::Index i = 0; i < alpha.size(); ++i) {
    if (std::abs(beta[i]) > 1e-10 * std::abs(alpha[i]) && std::abs(beta[i]) > 1e-14) finite.push_back(alpha[i] / beta[i]);
  }
  Eigen::VectorXcd ev(static_cast<Eigen::Index>(finite.size()));
  for (size_t i = 0; i < finite.size(); ++i) ev[static_cast<Eigen::Index>(i)] = finite[i];
  (void)amax;
  return Collect(ev, 0.0);
}

std::vector<std::vector<std::vector<Complex>>> FrequencyResponse(const DescriptorSystem& s,
                                                                  const std::vector<double>& f_hz) {
  const int n = s.n;
  const int m = static_cast<int>(s.B.size());
  const int p = static_cast<int>(s.C.size());
  if (m == 0 || p == 0) throw core::InputError("freqresp: needs an input and an output");
  std::vector<std::vector<std::vector<Complex>>> G(f_hz.size(), std::vector<std::vector<Complex>>(p, std::vector<Complex>(m)));
  if (n == 0) return G;
  // M(w) = jw E - A = J_y + jw J_y' on the network's pattern; columns scaled by the nominal values.
  std::vector<Index> Ap(s.col_ptr), Ai(s.row_index);
  const Index nz = Ap[n];
  std::vector<double> Ax(2 * static_cast<size_t>(std::max<Index>(nz, 1)), 0.0);
  klu_l_common common;
  klu_l_defaults(&common);
  klu_l_symbolic* symbolic = klu_l_analyze(n, Ap.data(), Ai.data(), &common);
  if (symbolic == nullptr) throw core::SolverError("freqresp: KLU symbolic analysis failed");
  klu_l_numeric* numeric = nullptr;
  std::vector<double> rhs(2 * static_cast<size_t>(n) * m), x;
  const auto cleanup = [&] {
    if (numeric) klu_zl_free_numeric(&numeric, &common);
    klu_l_free_symbolic(&symbolic, &common);
  };
  double bnorm = 0.0;
  for (const auto& b : s.B) {
    for (double v : b) bnorm = std::max(bnorm, std::abs(v));
  }
  for (size_t fi = 0; fi < f_hz.size(); ++fi) {
    const double w = 2.0 * std::numbers::pi * f_hz[fi];
    for (int j = 0; j < n; ++j) {
      for (Index k = Ap[j]; k < Ap[j + 1]; ++k) {
        Ax[2 * k] = -s.A[k] * s.nominal[j];
        Ax[2 * k + 1] = w * s.E[k] * s.nominal[j];
      }
    }
    for (int c = 0; c < m; ++c) {
      for (int i = 0; i < n; ++i) {
        rhs[2 * (static_cast<size_t>(c) * n + i)] = s.B[c][i];
        rhs[2 * (static_cast<size_t>(c) * n + i) + 1] = 0.0;
      }
    }
    // Refactor with the previous pivot order; a fresh factorisation if that is inaccurate.
    bool fresh = numeric == nullptr;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (fresh) {
        if (numeric) klu_zl_free_numeric(&numeric, &common);
        numeric = klu_zl_factor(Ap.data(), Ai.data(), Ax.data(), symbolic, &common);
        if (numeric == nullptr || common.status == KLU_SINGULAR) {
          cleanup();
          std::ostringstream msg;
          msg << "freqresp: (jw E - A) is singular at f = " << f_hz[fi] << " Hz";
          throw core::SolverError(msg.str());
        }
      } else if (!klu_zl_refactor(Ap.data(), Ai.data(), Ax.data(), symbolic, numeric, &common)) {
        fresh = true;
        continue;
      }
      x = rhs;
      klu_zl_solve(symbolic, numeric, n, m, x.data(), &common);
      // Residual check: max |M x - b| relative to max |b|.
      double worst = 0.0;
      for (int c = 0; c < m && !fresh; ++c) {
        std::vector<Complex> r(n);
        for (int i = 0; i < n; ++i) r[i] = -Complex(s.B[c][i], 0.0);
        for (int j = 0; j < n; ++j) {
          const Complex xj(x[2 * (static_cast<size_t>(c) * n + j)], x[2 * (static_cast<size_t>(c) * n + j) + 1]);
          for (Index k = Ap[j]; k < Ap[j + 1]; ++k) r[Ai[k]] += Complex(Ax[2 * k], Ax[2 * k + 1]) * xj;
        }
        for (const Complex& v : r) worst = std::max(worst, std::abs(v));
      }
      if (fresh || !(worst > 1e-9 * bnorm)) break;
      fresh = true;  // refactorisation lost accuracy: pivot again
    }
    for (int o = 0; o < p; ++o) {
      for (int c = 0; c < m; ++c) {
        Complex g = s.D.empty() ? Complex(0.0) : Complex(s.D[o][c]);
        for (int j = 0; j < n; ++j) {
          const Complex xj = Complex(x[2 * (static_cast<size_t>(c) * n + j)], x[2 * (static_cast<size_t>(c) * n + j) + 1]) *
                             s.nominal[j];
          if (s.C[o][j] != 0.0) g += s.C[o][j] * xj;
          if (!s.C_dot.empty() && s.C_dot[o][j] != 0.0) g += Complex(0.0, w) * s.C_dot[o][j] * xj;
        }
        G[fi][o][c] = g;
      }
    }
  }
  cleanup();
  return G;
}

std::vector<double> LogFrequencies(double f_min, double f_max, int points) {
  std::vector<double> f;
  if (points <= 1) return {f_min};
  const double l0 = std::log10(f_min), l1 = std::log10(f_max);
  for (int i = 0; i < points; ++i) f.push_back(std::pow(10.0, l0 + (l1 - l0) * i / (points - 1)));
  f.front() = f_min;
  f.back() = f_max;
  return f;
}

std::vector<double> UnwrappedPhaseDeg(const std::vector<Complex>& g) {
  std::vector<double> out;
  double offset = 0.0, prev = 0.0;
  for (size_t i = 0; i < g.size(); ++i) {
    double ph = std::arg(g[i]) * 180.0 / std::numbers::pi;
    if (i > 0) {
      while (ph + offset - prev > 180.0) offset -= 360.0;
      while (ph + offset - prev < -180.0) offset += 360.0;
    }
    prev = ph + offset;
    out.push_back(prev);
  }
  return out;
}

}  // namespace hydromech::solvers
