// ExperimentModel::Forward: the Jacobian from forward sensitivities (solvers/sensitivity.hpp).
// IDAS integrates s_j = dy/dtheta_j with the network's exact AD Jacobian; dF/dtheta_j is the
// central difference of the residual between networks loaded at theta_j +- h_j, evaluated at
// the run's own (t, y, y') and modes: a difference of smooth algebra, accurate to ~1e-10, not
// of whole simulations (whose tolerance noise the fallback has to step over).
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/errors.hpp"
#include "solvers/fit/experiment_model.hpp"
#include "solvers/fit/model_runs.hpp"
#include "solvers/sensitivity.hpp"

namespace hydromech::solvers::fit {

namespace {

constexpr double kResidualStep = 1e-4;  // relative: smooth h^2 truncation; 1e-6 feeds round-off to the error test (sensitivity.hpp)

/// The networks at theta_j + h_j and theta_j - h_j; a side the netlist refuses (a parameter on a
/// component's bound) is the base network, and the difference one-sided.
struct Perturbed {
  std::unique_ptr<ModelRun> plus, minus;
  double h = 0.0, span = 0.0;
  const core::Network* up = nullptr;
  const core::Network* down = nullptr;
};

std::unique_ptr<ModelRun> TryLoad(const netlists::FitSpec& spec, const netlists::FitExperiment& e,
                                  const std::vector<double>& theta, const core::Registry& registry) {
  try {
    return std::make_unique<ModelRun>(spec, e, theta, registry);
  } catch (const core::InputError&) {
    return nullptr;
  }
}

Perturbed Perturb(const netlists::FitSpec& spec, const netlists::FitExperiment& e, const std::vector<double>& theta,
                  int j, const ModelRun& base, const core::Registry& registry) {
  Perturbed p;
  p.h = kResidualStep * std::max(std::abs(theta[j]), ParameterScale(spec.parameters[j]));
  std::vector<double> t(theta);
  t[j] = theta[j] + p.h;
  p.plus = TryLoad(spec, e, t, registry);
  t[j] = theta[j] - p.h;
  p.minus = TryLoad(spec, e, t, registry);
  if (!p.plus && !p.minus) {
    throw core::InputError(spec.parameters[j].path + ": the netlist refuses " + spec.parameters[j].name +
                           " on both sides of " + core::RoundTripText(theta[j]));
  }
  p.up = p.plus ? p.plus->net.network.get() : base.net.network.get();
  p.down = p.minus ? p.minus->net.network.get() : base.net.network.get();
  p.span = (p.plus ? p.h : 0.0) + (p.minus ? p.h : 0.0);
  for (const core::Network* n : {p.up, p.down}) {
    if (n->variable_names() != base.net.network->variable_names()) {
      throw core::InputError(spec.parameters[j].path + ": " + spec.parameters[j].name +
                             " changes the network's unknowns; fit it with \"sensitivities\": \"central-differences\"");
    }
  }
  return p;
}

}  // namespace

Prediction ExperimentModel::Forward(const std::vector<double>& theta) const {
  const netlists::FitExperiment& e = experiment();
  const ModelRun base(spec_, e, theta, registry_);
  const core::Network& net = *base.net.network;
  const int n = num_parameters();
  std::vector<Perturbed> side;
  for (int j = 0; j < n; ++j) side.push_back(Perturb(spec_, e, theta, j, base, registry_));
  const size_t size = static_cast<size_t>(net.size());
  std::vector<double> fa(size), fb(size), ya(size), yb(size), ypa(size), ypb(size);
  SensitivityRequest request;
  request.num_parameters = n;
  request.error_control = false;  // a Jacobian for Gauss-Newton: 1e-3 is ample, at a sixth of the cost
  for (int j = 0; j < n; ++j) request.scale.push_back(std::max(std::abs(theta[j]), ParameterScale(spec_.parameters[j])));
  request.dfdp = [&](int j, double t, const double* y, const double* yp, const core::Discrete& d, double* out) {
    side[j].up->Residual(t, y, yp, fa.data(), &d);
    side[j].down->Residual(t, y, yp, fb.data(), &d);
    for (size_t k = 0; k < size; ++k) out[k] = (fa[k] - fb[k]) / side[j].span;
  };
  const std::vector<ColumnProbe> probes = FindColumnProbes(base.net, e);
  Trajectory traj;
  traj.columns = static_cast<int>(probes.size());
  traj.n = n;
  // d column / d theta_j: a variable's sensitivity as it is; a through value (a flow, a force)
  // by the directional difference along (s_j, s_j') with the parameter moved alike.
  const auto derivative = [&](const ColumnProbe& c, int j, double t, const double* y, const double* yp,
                              const core::Discrete& d, const double* s, const double* sp) {
    if (c.probe.kind == core::Network::Probe::kVariable) return c.factor * s[c.probe.index];
    if (c.probe.kind == core::Network::Probe::kDerivative) return c.factor * sp[c.probe.index];
    const Perturbed& p = side[j];
    const double up = p.plus ? p.h : 0.0, down = p.minus ? p.h : 0.0;
    for (size_t k = 0; k < size; ++k) {
      ya[k] = y[k] + up * s[k], yb[k] = y[k] - down * s[k];
      ypa[k] = yp[k] + up * sp[k], ypb[k] = yp[k] - down * sp[k];
    }
    return c.factor * (p.up->Evaluate(c.probe, t, ya.data(), ypa.data(), &d) -
                       p.down->Evaluate(c.probe, t, yb.data(), ypb.data(), &d)) / p.span;
  };
  const SolverStats stats = SimulateWithSensitivities(
      net, options_, request,
      [&](double t, const double* y, const double* yp, const core::Discrete& d, const double* const* yS,
          const double* const* ypS) {
        traj.t.push_back(t);
        for (const ColumnProbe& c : probes) {
          traj.value.push_back(c.factor * net.Evaluate(c.probe, t, y, yp, &d));
          for (int j = 0; j < n; ++j) traj.sens.push_back(derivative(c, j, t, y, yp, d, yS[j], ypS[j]));
        }
      });
  Prediction out;
  out.value = traj.At(points_);
  out.jacobian = traj.JacobianAt(points_);
  out.steps = stats.steps;
  return out;
}

}  // namespace hydromech::solvers::fit
