// Forward parameter sensitivities (solvers/sensitivity.hpp) against closed forms and against
// central differences of whole simulations. dF/dp is built as the fit builds it: the netlist
// loaded at p_i +- h and the residuals of the two networks differenced.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "solvers/sensitivity.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using Loader = std::function<netlists::LoadedNetlist(const std::vector<netlists::Override>&)>;

struct Parameter {
  std::string name;  // a netlist parameter or "instance.param", as --set takes it
  double value;      // its value in the netlist, SI
};

std::string Number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// dF/dp_i by central differences of the residual between networks loaded at p_i +- h,
/// h = 1e-6 |p_i| (the residual is smooth in p; round-off ~1e-16 / 1e-6 of F's terms).
class ResidualDifferences {
 public:
  ResidualDifferences(const Loader& load, const std::vector<Parameter>& params, const core::Network& base)
      : f_plus_(base.size()), f_minus_(base.size()) {
    for (const Parameter& p : params) {
      const double h = 1e-6 * std::abs(p.value);
      Pair pair{load({{p.name, Number(p.value + h)}}), load({{p.name, Number(p.value - h)}}), h};
      EXPECT_EQ(pair.plus.network->variable_names(), base.variable_names()) << p.name;
      EXPECT_EQ(pair.minus.network->variable_names(), base.variable_names()) << p.name;
      pairs_.push_back(std::move(pair));
      scale_.push_back(std::abs(p.value));
    }
  }

  solvers::SensitivityRequest Request() {
    solvers::SensitivityRequest r;
    r.num_parameters = static_cast<int>(pairs_.size());
    r.dfdp = [this](int i, double t, const double* y, const double* yp, const core::Discrete& d, double* dfdp) {
      const Pair& p = pairs_[i];
      p.plus.network->Residual(t, y, yp, f_plus_.data(), &d);
      p.minus.network->Residual(t, y, yp, f_minus_.data(), &d);
      for (size_t j = 0; j < f_plus_.size(); ++j) dfdp[j] = (f_plus_[j] - f_minus_[j]) / (2.0 * p.h);
    };
    r.scale = scale_;
    return r;
  }

 private:
  struct Pair {
    netlists::LoadedNetlist plus, minus;
    double h;
  };
  std::vector<Pair> pairs_;
  std::vector<double> scale_;
  std::vector<double> f_plus_, f_minus_;
};

/// Unknowns of the network at the output times: value[o][k], and with sensitivities
/// ds[i][o][k] = d value[o][k] / dp_i.
struct Trace {
  std::vector<double> t;
  std::vector<std::vector<double>> value;
  std::vector<std::vector<std::vector<double>>> ds;
  solvers::SolverStats stats;
  double seconds = 0.0;
};

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Trace Plain(const core::Network& net, const solvers::SimulationOptions& o, const std::vector<int>& vars) {
  Trace tr;
  tr.value.resize(vars.size());
  const auto start = std::chrono::steady_clock::now();
  tr.stats = solvers::Simulate(net, o, [&](double t, const double* y, const double*, const core::Discrete&) {
    tr.t.push_back(t);
    for (size_t k = 0; k < vars.size(); ++k) tr.value[k].push_back(y[vars[k]]);
  });
  tr.seconds = SecondsSince(start);
  return tr;
}

Trace WithSensitivities(const core::Network& net, const solvers::SimulationOptions& o, const std::vector<int>& vars,
                        const solvers::SensitivityRequest& request) {
  Trace tr;
  tr.value.resize(vars.size());
  tr.ds.assign(request.num_parameters, std::vector<std::vector<double>>(vars.size()));
  const auto start = std::chrono::steady_clock::now();
  tr.stats = solvers::SimulateWithSensitivities(
      net, o, request,
      [&](double t, const double* y, const double*, const core::Discrete&, const double* const* yS,
          const double* const*) {
        tr.t.push_back(t);
        for (size_t k = 0; k < vars.size(); ++k) {
          tr.value[k].push_back(y[vars[k]]);
          for (int i = 0; i < request.num_parameters; ++i) tr.ds[i][k].push_back(yS[i][vars[k]]);
        }
      });
  tr.seconds = SecondsSince(start);
  return tr;
}

int Variable(const core::Network& net, const std::string& probe) {
  const core::Network::Probe p = net.FindProbe(probe);
  EXPECT_EQ(p.kind, core::Network::Probe::kVariable) << probe;
  return p.index;
}

Loader TextLoader(const std::string& json) {
  return [json](const std::vector<netlists::Override>& set) { return testing::Load(json, set); };
}

// A volume charged through a laminar restriction from a pressure source, start p = 0:
// p(t) = PS (1 - exp(-k t)), k = G beta / V (constant bulk modulus: no air).
constexpr const char* kCharge = R"({
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "components": {
    "src": {"type": "hydraulic.PressureSource", "params": {"p": "100 bar"}},
    "r":   {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}
  },
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
  "simulation": {"t_end": 0.2, "rtol": 1e-8, "atol": 1e-8, "output_interval": "5 ms", "init": "given"}
})";

TEST(Sensitivity, ChargedVolumeAgainstTheClosedForm) {
  const Loader load = TextLoader(kCharge);
  const auto net = load({});
  const std::vector<Parameter> params = {{"r.G", 1e-11}, {"vol.V", 1e-3}, {"src.p", 100e5}};
  ResidualDifferences dfdp(load, params, *net.network);
  const Trace tr = WithSensitivities(*net.network, net.simulation, {Variable(*net.network, "vol.a.p")}, dfdp.Request());
  const double PS = 100e5, G = 1e-11, V = 1e-3, beta = 1.8e9, k = G * beta / V;
  ASSERT_EQ(tr.t.size(), 41u);
  double worst[3] = {0.0, 0.0, 0.0};
  for (size_t m = 0; m < tr.t.size(); ++m) {
    const double t = tr.t[m], e = std::exp(-k * t);
    const double exact[3] = {PS * t * beta / V * e, -PS * t * G * beta / (V * V) * e, 1.0 - e};
    const double typical[3] = {PS / G, PS / V, 1.0};  // |dp/dp_i| ~ PS / p_i
    for (int i = 0; i < 3; ++i) worst[i] = std::max(worst[i], std::abs(tr.ds[i][0][m] - exact[i]) / typical[i]);
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(worst[i], 1e-6) << params[i].name;
  EXPECT_GT(tr.stats.sensitivity_residual_evals, 0);
}

// From the steady state p = PS G1 / (G1 + G2) between two restrictions, then the source steps
// to 2 PS at t = 0.1 s (a breakpoint): p = PS a (2 - e), a = G1/(G1+G2), e = exp(-(t - 0.1) k),
// k = (G1 + G2) beta / V. The steady initial sensitivities and their continuation.
constexpr const char* kDivider = R"({
  "fluids": {"oil": {"rho": 876, "nu": "46 cSt", "beta_l": "1.8 GPa", "air": "none"}},
  "components": {
    "ps":   {"type": "signal.Table", "params": {"interpolation": "hold", "points": [[0, 100e5], [0.1, 200e5]]}},
    "src":  {"type": "hydraulic.PressureSource"},
    "r1":   {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
    "vol":  {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
    "r2":   {"type": "hydraulic.LaminarRestriction", "params": {"G": 2e-11}},
    "tank": {"type": "hydraulic.Tank"}
  },
  "connections": [["ps.y", "src.p_in"], ["src.a", "r1.a"], ["r1.b", "vol.a", "r2.a"], ["r2.b", "tank.a"]],
  "simulation": {"t_end": 0.3, "rtol": 1e-8, "atol": 1e-8, "output_interval": "5 ms", "init": "steady"}
})";

TEST(Sensitivity, SteadyDividerThroughAStepAgainstTheClosedForm) {
  const Loader load = TextLoader(kDivider);
  const auto net = load({});
  const std::vector<Parameter> params = {{"r1.G", 1e-11}, {"r2.G", 2e-11}, {"vol.V", 1e-3}};
  ResidualDifferences dfdp(load, params, *net.network);
  const Trace tr = WithSensitivities(*net.network, net.simulation, {Variable(*net.network, "vol.a.p")}, dfdp.Request());
  const double PS = 100e5, G1 = 1e-11, G2 = 2e-11, V = 1e-3, beta = 1.8e9;
  const double A = G1 + G2, a = G1 / A, k = A * beta / V;
  double worst[3] = {0.0, 0.0, 0.0};
  for (size_t m = 0; m < tr.t.size(); ++m) {
    const double s = std::max(0.0, tr.t[m] - 0.1), e = tr.t[m] < 0.1 ? 1.0 : std::exp(-k * s);
    const double exact[3] = {PS * G2 / (A * A) * (2.0 - e) + PS * a * e * s * beta / V,
                             -PS * G1 / (A * A) * (2.0 - e) + PS * a * e * s * beta / V,
                             -PS * a * e * k * s / V};
    const double typical[3] = {PS / G1, PS / G2, PS / V};
    for (int i = 0; i < 3; ++i) worst[i] = std::max(worst[i], std::abs(tr.ds[i][0][m] - exact[i]) / typical[i]);
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(worst[i], 1e-6) << params[i].name;
}

// A mass on a damper at rest: every position is a steady state, dF/dy is singular.
constexpr const char* kFloatingMass = R"({
  "components": {
    "wall": {"type": "mechanical.Fixed"},
    "d": {"type": "mechanical.Damper", "params": {"d": 20}},
    "m": {"type": "mechanical.Mass", "params": {"m": "1 kg"}}
  },
  "connections": [["wall.flange", "d.a"], ["d.b", "m.flange"]],
  "simulation": {"t_end": 0.1, "init": "steady"}
})";

TEST(Sensitivity, SingularSteadyStateAndBadRequestsAreRefused) {
  const Loader load = TextLoader(kFloatingMass);
  const auto net = load({});
  ResidualDifferences dfdp(load, {{"d.d", 20.0}}, *net.network);
  const auto none = [](double, const double*, const double*, const core::Discrete&, const double* const*,
                       const double* const*) {};
  try {
    solvers::SimulateWithSensitivities(*net.network, net.simulation, dfdp.Request(), none);
    FAIL() << "no error";
  } catch (const core::SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("nonsingular dF/dy"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("singular column: d.b.s"), std::string::npos) << e.what();  // the position
    EXPECT_NE(std::string(e.what()).find("\"init\": \"given\""), std::string::npos) << e.what();
  }
  solvers::SimulationOptions given = net.simulation;
  given.init = solvers::InitMode::kGiven;
  EXPECT_NO_THROW(solvers::SimulateWithSensitivities(*net.network, given, dfdp.Request(), none));
  solvers::SimulationOptions reduced = given;  // the default: sensitivities run on the whole network anyway
  reduced.reduce = true;
  EXPECT_NO_THROW(solvers::SimulateWithSensitivities(*net.network, reduced, dfdp.Request(), none));
  solvers::SensitivityRequest bad = dfdp.Request();
  bad.scale = {1.0, 2.0};
  EXPECT_THROW(solvers::SimulateWithSensitivities(*net.network, given, bad, none), core::InputError);
  bad.scale = {0.0};
  EXPECT_THROW(solvers::SimulateWithSensitivities(*net.network, given, bad, none), core::InputError);
}

// The reduced brake system, scenario 1, from its steady state at t0 through the step of u at
// 1 s (a breakpoint) and the opening of the valve's port A (an event, 1.007 s) to 1.5 s: dy/dp of
// the brake pressure and the piston position for five parameters (at rtol 1e-9) against central
// differences of whole simulations at p (1 +- 1e-4).
// The differences are run at rtol 1e-13: their error is the simulations' divided by 2e-4 p, and
// at rtol 1e-9 that is 1e-3 of dp/dR (R, the air content, moves p by 1e-2 of its value). The
// trace stops at 1.5 s: V0 shifts the 25 Hz ringing of the piston on the oil, and the phase error
// of the difference quotient, (1e-4 w t)^2 / 24, reaches 1e-5 at 2 s; after the lining lifts off
// (3.03 s, a nearly tangential crossing) the response is nonlinear in p at 1e-4 (the difference
// quotients converge to the sensitivities only below h = 1e-5).
TEST(Sensitivity, ReducedBrakeSystemAgainstCentralDifferencesOfSimulations) {
  const std::string path = std::string(HYDROMECH_SOURCE_DIR) + "/netlists/reduced_brake_system.json";
  const Loader load = [&](const std::vector<netlists::Override>& set) {
    return netlists::LoadNetlistFile(path, set, DefaultRegistry());
  };
  const auto net = load({});
  solvers::SimulationOptions o = net.simulation;
  o.t_end = 1.5;
  o.rtol = o.atol = 1e-9;
  const std::vector<Parameter> params = {
      {"R", 0.005}, {"x0", 0.0165}, {"PA_x0", 0.82}, {"u0", -0.02}, {"V0", 4.44e-3}};
  const std::vector<std::string> outputs = {"V0.a.p", "stand.shoe.flange.s"};  // p_brake, x_piston
  std::vector<int> vars;
  for (const std::string& name : outputs) vars.push_back(Variable(*net.network, name));
  ResidualDifferences dfdp(load, params, *net.network);
  const Trace sens = WithSensitivities(*net.network, o, vars, dfdp.Request());
  const Trace plain = Plain(*net.network, o, vars);
  ASSERT_EQ(sens.t.size(), plain.t.size());
  std::cout << "sensitivity run " << sens.seconds << " s (" << sens.stats.steps << " steps), plain run "
            << plain.seconds << " s (" << plain.stats.steps << " steps)\n";
  solvers::SimulationOptions reference = o;
  reference.rtol = reference.atol = 1e-13;
  for (size_t i = 0; i < params.size(); ++i) {
    const double h = 1e-4 * std::abs(params[i].value);
    const auto plus = load({{params[i].name, Number(params[i].value + h)}});
    const auto minus = load({{params[i].name, Number(params[i].value - h)}});
    const Trace up = Plain(*plus.network, reference, vars), down = Plain(*minus.network, reference, vars);
    ASSERT_EQ(up.t.size(), sens.t.size());
    ASSERT_EQ(down.t.size(), sens.t.size());
    for (size_t k = 0; k < vars.size(); ++k) {
      double largest = 0.0, worst = 0.0, worst_t = 0.0;
      for (double v : sens.ds[i][k]) largest = std::max(largest, std::abs(v));
      for (size_t m = 0; m < sens.t.size(); ++m) {
        const double diff = std::abs(sens.ds[i][k][m] - (up.value[k][m] - down.value[k][m]) / (2.0 * h));
        if (diff > worst) worst = diff, worst_t = sens.t[m];
      }
      std::cout << "d " << outputs[k] << " / d " << params[i].name << ": max |S| " << largest
                << ", max |S - FD| / max |S| " << worst / largest << " at t = " << worst_t << " s\n";
      EXPECT_GT(largest, 0.0);
      EXPECT_LT(worst, 1e-5 * largest) << outputs[k] << " / " << params[i].name << " at t = " << worst_t;
    }
  }
}

}  // namespace
}  // namespace hydromech
