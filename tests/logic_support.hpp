#pragma once
// Simulating networks of logic blocks (components/signal/logic.hpp): a netlist from its
// components and connections, the time each boolean output spends high integrated
// exactly by an integrator (signal.PID with kp = 0, ki = 1: I' = y), and checks against
// the expected high intervals. The integral of a 0/1 output has no interpolation error,
// so it gives the switching times to round-off wherever the output grid falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hydromech::testing {

/// A boolean output is 1 on [from, to) (from < 0: since before the start; to = inf: until the end).
struct High {
  double from, to;
};

struct LogicRun {
  Trajectory tr;
  std::vector<std::string> names;
  solvers::SolverStats stats;
  const std::vector<double>& operator[](const std::string& n) const {
    const auto it = std::find(names.begin(), names.end(), n);
    if (it == names.end()) throw std::runtime_error("no output " + n);
    return tr[static_cast<size_t>(it - names.begin())];
  }
};

/// The integrator's instance for a boolean output "blk.y": "time_blk_y".
inline std::string TimeOf(std::string signal) {
  std::replace(signal.begin(), signal.end(), '.', '_');
  return "time_" + signal;
}

/// A boolean output and its value at the start (its integrator integrates y - y0, so
/// that the steady start has a steady state).
struct Timed {
  std::string signal;
  double y0 = 0.0;
};

/// Adds `port` to the connection that lists `node` (a port in it), or a new connection.
inline void Connect(std::string& connections, const std::string& node, const std::string& port) {
  const std::string quoted = "\"" + node + "\"";
  const size_t at = connections.find(quoted);
  if (at == std::string::npos) {
    connections += ", [" + quoted + ", \"" + port + "\"]";
  } else {
    connections.insert(at + quoted.size(), ", \"" + port + "\"");
  }
}

/// A netlist of `components` (JSON members) and `connections` (JSON arrays), its `outputs`
/// and the time each of `timed` spends high (outputs TimeOf(s).y), simulated to t_end.
inline LogicRun RunLogic(std::string components, std::string connections, const std::vector<std::string>& outputs,
                         const std::vector<Timed>& timed, double t_end, const std::string& init = "steady") {
  std::vector<std::string> all = outputs;
  for (const Timed& s : timed) {
    const std::string i = TimeOf(s.signal);
    components += R"(, ")" + i + R"(": {"type": "signal.PID", "params": {"kp": 0, "ki": 1}}, ")" + i +
                  R"(_y0": {"type": "signal.Constant", "params": {"k": )" + std::to_string(s.y0) + "}}";
    Connect(connections, s.signal, i + ".r");
    connections += R"(, [")" + i + R"(_y0.y", ")" + i + R"(.m"])";
    all.push_back(i + ".y");
  }
  std::string out;
  for (const std::string& o : all) out += (out.empty() ? "\"" : ", \"") + o + "\"";
  const auto net = Load(R"({"components": {)" + components + R"(}, "connections": [)" + connections +
                        R"(], "simulation": {"t_end": )" + std::to_string(t_end) +
                        R"(, "output_interval": 0.005, "rtol": 1e-8, "atol": 1e-10, "init": ")" + init +
                        R"("}, "outputs": [)" + out + "]}");
  LogicRun r;
  r.tr = Simulate(net, OptionsOf(net), &r.stats);
  r.names = all;
  return r;
}

/// The time spent high up to t.
inline double HighTime(const std::vector<High>& high, double t) {
  double sum = 0.0;
  for (const High& h : high) sum += std::max(0.0, std::min(t, h.to) - std::max(h.from, 0.0));
  return sum;
}

/// The boolean `signal` (also given to RunLogic as timed, with y0 = 1 where the first
/// interval starts before 0) is 1 exactly on the intervals `high`: its value at every
/// output time away from the switching times, and the time it spent high at every output
/// time to 1e-9 s.
inline void ExpectHigh(const LogicRun& r, const std::string& signal, const std::vector<High>& high) {
  const std::vector<double>& y = r[signal];
  const std::vector<double>& time = r[TimeOf(signal) + ".y"];  // integral of y - y0
  const double y0 = !high.empty() && high.front().from < 0.0 ? 1.0 : 0.0;
  for (size_t i = 0; i < r.tr.t.size(); ++i) {
    const double t = r.tr.t[i];
    EXPECT_NEAR(time[i], HighTime(high, t) - y0 * t, 1e-9) << signal << " at t = " << t;
    bool near_switch = false, inside = false;
    for (const High& h : high) {
      near_switch |= std::abs(t - h.from) < 1e-6 || std::abs(t - h.to) < 1e-6;
      inside |= t >= h.from && t < h.to;
    }
    if (!near_switch) {
      EXPECT_EQ(y[i], inside ? 1.0 : 0.0) << signal << " at t = " << t;
    }
  }
}

}  // namespace hydromech::testing
