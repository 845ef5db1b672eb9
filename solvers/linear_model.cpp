#include "solvers/linear_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace hydromech::solvers {

namespace {

/// The output row: an alias of the netlist (with its scale) or a probe.
struct OutputChoice {
  core::Network::Probe probe{};
  double scale = 1.0;
  std::string unit;    // of the output row as scaled: the alias's unit or the probe's SI unit
  bool alias = false;  // a netlist output: the same probe in a reloaded netlist
};

OutputChoice AddOutput(const netlists::LoadedNetlist& net, const std::string& output, DescriptorSystem& sys) {
  OutputChoice o;
  for (size_t i = 0; i < net.outputs.size() && !o.alias; ++i) {
    if (net.outputs[i].name == output) o = {net.probes[i], net.outputs[i].scale, net.outputs[i].unit, true};
  }
  if (!o.alias) {
    try {
      o.probe = netlists::FindOutputProbe(*net.network, output);
      o.unit = net.network->ProbeUnit(o.probe);
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--output: ") + e.what());
    }
  }
  std::vector<double> c, c_dot;
  OutputRow(*net.network, o.probe, sys, o.scale, c, c_dot);
  sys.C.push_back(c);
  sys.C_dot.push_back(c_dot);
  sys.output_names.push_back(output);
  sys.D.assign(1, std::vector<double>(1, 0.0));
  return o;
}

void CheckRealParameter(const core::Network& net, const std::string& input) {
  const size_t dot = input.rfind('.');
  const int inst = dot == std::string::npos ? -1 : net.FindInstance(input.substr(0, dot));
  const std::string param = dot == std::string::npos ? "" : input.substr(dot + 1);
  bool is_param = false;
  if (inst >= 0) {
    for (const core::ParamDecl& d : net.component(inst).declaration().params) {
      is_param |= d.name == param && d.kind == core::ParamKind::kReal;
    }
  }
  if (!is_param) {
    throw core::InputError("--input '" + input +
                           "': expected a signal (a signal output such as u.y, or a connected signal input) or a "
                           "real parameter of a component (a source's set value such as src.p)");
  }
}

/// A parameter entering affinely: B = -dF/dparameter and D from reloading at three values.
std::vector<double> ParameterInputColumn(const netlists::LoadedNetlist& loaded, const LinearRequest& r,
                                         const OutputChoice& o, const ReloadFn& reload, DescriptorSystem& sys) {
  const core::Network& net = *loaded.network;
  CheckRealParameter(net, r.input);
  std::vector<std::vector<double>> F;
  std::vector<double> out;
  for (double v : {1.0, 2.0, 3.0}) {
    const netlists::LoadedNetlist other = reload({r.input, std::to_string(v)});
    if (other.network->size() != net.size()) throw core::InputError("--input " + r.input + ": changes the network's structure");
    std::vector<double> f(net.size());
    other.network->Residual(sys.t, sys.y.data(), sys.yp.data(), f.data());
    F.push_back(f);
    const core::Network::Probe pr = o.alias ? o.probe : netlists::FindOutputProbe(*other.network, r.output);
    out.push_back(o.scale * other.network->Evaluate(pr, sys.t, sys.y.data(), sys.yp.data()));
  }
  std::vector<double> b(net.size(), 0.0);
  double bmax = 0.0, nonlinear = 0.0;
  for (int row = 0; row < net.size(); ++row) {
    b[row] = -(F[1][row] - F[0][row]);
    const double d2 = -(F[2][row] - F[1][row]);
    bmax = std::max(bmax, std::abs(b[row]));
    nonlinear = std::max(nonlinear, std::abs(d2 - b[row]));
  }
  if (bmax == 0.0) throw core::InputError("--input " + r.input + ": the parameter has no effect on the equations here");
  if (nonlinear > 1e-6 * bmax) {
    throw core::InputError("--input " + r.input +
                           ": the parameter enters the equations nonlinearly; drive the component from a "
                           "signal.Constant and name its output (e.g. u.y) instead");
  }
  sys.D[0][0] = out[1] - out[0];
  return b;
}

}  // namespace

LinearModel BuildLinearModel(const netlists::LoadedNetlist& net, const LinearRequest& request, const ReloadFn& reload) {
  const core::Network& network = *net.network;
  double t = 0.0;
  std::vector<double> y, yp;
  OperatingPoint(network, request.options, request.at, t, y, yp);
  LinearModel m;
  m.warnings = network.TerminationWarnings(y.data());
  m.sys = Linearize(network, t, y, yp);
  const OutputChoice o = AddOutput(net, request.output, m.sys);
  std::vector<double> b;  // a signal, else a parameter entering affinely
  if (SignalInputColumn(network, request.input, m.sys, b)) {
    m.input_kind = "signal";
  } else {
    b = ParameterInputColumn(net, request, o, reload, m.sys);
    m.input_kind = "parameter";
    const size_t dot = request.input.rfind('.');
    for (const core::ParamDecl& d : network.component(network.FindInstance(request.input.substr(0, dot))).declaration().params) {
      if (d.name == request.input.substr(dot + 1)) m.input_unit = d.unit == "1" ? "" : d.unit;
    }
  }
  m.output_unit = o.unit;
  m.output_probe = o.probe;
  m.sys.B.push_back(b);
  m.sys.input_names.push_back(request.input);
  return m;
}

}  // namespace hydromech::solvers
