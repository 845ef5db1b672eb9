#pragma once
// Linearising a netlist given as text, for the linear-analysis and transmission-line tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solvers/linear_analysis.hpp"
#include "test_support.hpp"

namespace hydromech::testing {

struct Linearised {
  netlists::LoadedNetlist net;
  solvers::DescriptorSystem sys;
};

/// The steady state (at_time < 0) or the state at at_time, inputs: signals, outputs: probes
/// or the netlist's output aliases.
inline Linearised LinearizeLoaded(netlists::LoadedNetlist loaded, const std::vector<std::string>& inputs,
                                  const std::vector<std::string>& outputs, double at_time = -1.0) {
  Linearised l{std::move(loaded), {}};
  const core::Network& net = *l.net.network;
  double t = 0.0;
  std::vector<double> y, yp;
  solvers::OperatingPoint(net, OptionsOf(l.net), at_time, t, y, yp);
  l.sys = solvers::Linearize(net, t, y, yp);
  for (const std::string& in : inputs) {
    std::vector<double> b;
    EXPECT_TRUE(solvers::SignalInputColumn(net, in, l.sys, b)) << in << " is not a signal";
    l.sys.B.push_back(b);
    l.sys.input_names.push_back(in);
  }
  for (const std::string& out : outputs) {
    std::vector<double> c, cd;
    core::Network::Probe probe = {};
    double scale = 1.0;
    bool alias = false;
    for (size_t i = 0; i < l.net.outputs.size() && !alias; ++i) {
      if (l.net.outputs[i].name != out) continue;
      probe = l.net.probes[i];
      scale = l.net.outputs[i].scale;
      alias = true;
    }
    solvers::OutputRow(net, alias ? probe : netlists::FindOutputProbe(net, out), l.sys, scale, c, cd);
    l.sys.C.push_back(c);
    l.sys.C_dot.push_back(cd);
    l.sys.output_names.push_back(out);
  }
  l.sys.D.assign(outputs.size(), std::vector<double>(inputs.size(), 0.0));
  return l;
}

inline Linearised LinearizeNetlist(const std::string& json, const std::vector<std::string>& inputs,
                                   const std::vector<std::string>& outputs, double at_time = -1.0) {
  return LinearizeLoaded(Load(json), inputs, outputs, at_time);
}

/// A netlist file (relative paths such as "extends" resolve against its folder).
inline Linearised LinearizeFile(const std::string& path, const std::vector<netlists::Override>& overrides,
                                const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  return LinearizeLoaded(netlists::LoadNetlistFile(path, overrides, DefaultRegistry()), inputs, outputs);
}

/// The single-input single-output response at the frequencies f.
inline std::vector<solvers::Complex> Siso(const solvers::DescriptorSystem& sys, const std::vector<double>& f,
                                          int out = 0, int in = 0) {
  const auto G = solvers::FrequencyResponse(sys, f);
  std::vector<solvers::Complex> g;
  for (const auto& gf : G) g.push_back(gf[out][in]);
  return g;
}

}  // namespace hydromech::testing
