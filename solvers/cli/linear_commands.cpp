// hydromech linearize / freqresp (docs/linear-analysis.md).
//   hydromech linearize NETLIST --input NAME --output NAME [--at steady|T] [-o OUT.json] [--set ...]
//   hydromech freqresp NETLIST --input NAME --output NAME (--f-min F --f-max F [--points N] | --frequencies F,...)
//                      -o bode.csv [--plot bode.png] [--title TEXT] [--at steady|T] [--set ...]
// Inputs and outputs as solvers/linear_model.hpp names them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/loader.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"
#include "solvers/linear_analysis.hpp"
#include "solvers/linear_model.hpp"
#include "solvers/output_file.hpp"
#include "solvers/plot.hpp"

namespace hydromech::cli {

namespace {

struct LinearArguments {
  std::string netlist;
  std::string input, output;
  std::string input_unit, output_unit;  // display units: --input u.y:% --output p:bar
  std::string at = "steady";
  std::string out_file;
  std::string plot, title;
  std::vector<netlists::Override> overrides;
  SimulationFlags settings;  // --rtol, --atol, --t0, --init, ... (the steady state / simulation to --at)
  std::optional<double> f_min, f_max;
  std::vector<double> f_list;
  int points = 400;
  int max_pole_states = 3000;
};

int WholeNumber(const std::string& flag, const std::string& text, double min) {
  const double v = ParseQuantityArgument(flag, text, "1");
  if (!(v >= min) || v != std::floor(v) || v > 1e9) {
    throw core::InputError(flag + ": expected a whole number >= " + std::to_string(static_cast<int>(min)));
  }
  return static_cast<int>(v);
}

const CommandSpec<LinearArguments>& LinearSpec(const std::string& command) {
  using A = LinearArguments;
  using O = CliOption<A>;
  const std::vector<O> common = {
      {{"--input"}, "NAME[:UNIT]", "a signal (u.y, or the signal input it drives) or an affine parameter (src.p)",
       [](A& a, const std::string& v) { a.input = v; }},
      {{"--output"}, "NAME[:UNIT]", "an output alias or a probe (hydromech vars)", [](A& a, const std::string& v) { a.output = v; }},
      {{"--at"}, "steady|T", "the operating point: the steady state (default) or the state of a run at time T",
       [](A& a, const std::string& v) { a.at = v; }},
      {{"--set"}, "NAME=VALUE", "a netlist or component parameter, as for run; repeatable",
       [](A& a, const std::string& v) { a.overrides.push_back(netlists::ParseOverride(v)); }},
  };
  std::vector<O> lin = common, fr = common;
  lin.push_back({{"-o", "--out"}, "OUT.json", "the descriptor system and its poles (default stdout)",
                 [](A& a, const std::string& v) { a.out_file = v; }});
  lin.push_back({{"--max-pole-states"}, "N", "no poles above N states (default 3000)",
                 [](A& a, const std::string& v) { a.max_pole_states = WholeNumber("--max-pole-states", v, 0); }});
  fr.push_back({{"-o", "--out"}, "bode.csv", "the response: f, magnitude, dB, phase, real, imag (units in the header)",
                [](A& a, const std::string& v) { a.out_file = v; }});
  fr.push_back({{"--f-min"}, "F", "lowest frequency (0.1Hz)", [](A& a, const std::string& v) { a.f_min = ParseQuantityArgument("--f-min", v, "Hz"); }});
  fr.push_back({{"--f-max"}, "F", "highest frequency", [](A& a, const std::string& v) { a.f_max = ParseQuantityArgument("--f-max", v, "Hz"); }});
  fr.push_back({{"--points"}, "N", "log-spaced frequencies (default 400)",
                [](A& a, const std::string& v) { a.points = WholeNumber("--points", v, 2); }});
  fr.push_back({{"--frequencies"}, "F1,F2,...", "these frequencies instead", [](A& a, const std::string& v) {
                  for (const std::string& item : SplitList(v)) {
                    const double f = ParseQuantityArgument("--frequencies", item, "Hz");
                    if (!(f > 0.0)) throw core::InputError("--frequencies: " + item + " is not a positive frequency");
                    a.f_list.push_back(f);
                  }
                }});
  fr.push_back({{"--plot"}, "bode.png", "magnitude and phase against log f (gnuplot)", [](A& a, const std::string& v) { a.plot = v; }});
  fr.push_back({{"--title"}, "TEXT", "the plot's title", [](A& a, const std::string& v) { a.title = v; }});
  static const CommandSpec<A> linearize{"linearize", "NETLIST --input NAME --output NAME [options]",
                                        "the descriptor system E dx/dt = A x + B u, y = C x + C_dot dx/dt + D u at an "
                                        "operating point, and its poles (docs/linear-analysis.md)",
                                        lin, true, ""};
  static const CommandSpec<A> freqresp{"freqresp", "NETLIST --input NAME[:UNIT] --output NAME[:UNIT] --f-min F --f-max F -o bode.csv",
                                       "the frequency response of the linearised system; the magnitude is in the output's "
                                       "unit per unit of the input (display units with NAME:UNIT, e.g. --output p:bar "
                                       "--input u.y:%)",
                                       fr, true, ""};
  return command == "linearize" ? linearize : freqresp;
}

/// nullopt-like: false when --help was asked (printed).
bool ParseArguments(const std::string& command, const std::vector<std::string>& args, LinearArguments& a) {
  std::vector<std::string> positionals;
  if (!ParseCommand(LinearSpec(command), args, a, positionals, &a.settings)) {
    std::fputs(CommandHelp(LinearSpec(command)).c_str(), stdout);
    return false;
  }
  if (positionals.size() > 1) throw core::InputError(command + ": unexpected argument " + positionals[1] + " (one netlist)");
  if (!positionals.empty()) a.netlist = positionals[0];
  if (a.netlist.empty()) throw core::InputError(command + ": missing NETLIST");
  for (auto [name, unit] : {std::pair{&a.input, &a.input_unit}, std::pair{&a.output, &a.output_unit}}) {
    if (const size_t colon = name->rfind(':'); colon != std::string::npos) {
      *unit = name->substr(colon + 1);
      *name = name->substr(0, colon);
    }
  }
  if (a.input.empty()) throw core::InputError(command + ": missing --input NAME (a signal such as u.y, or src.p)");
  if (a.output.empty()) throw core::InputError(command + ": missing --output NAME (an output alias or a probe)");
  if (command == "freqresp") {
    if (a.f_list.empty()) {
      if (!a.f_min || !a.f_max) throw core::InputError("freqresp: --f-min and --f-max are required (or --frequencies)");
      if (!(*a.f_min > 0.0)) throw core::InputError("--f-min: must be positive");
      if (!(*a.f_max > *a.f_min)) throw core::InputError("--f-max: must be above --f-min");
    }
    if (a.out_file.empty()) throw core::InputError("freqresp: missing -o bode.csv");
  }
  return true;
}

/// The linearised system with one input and one output, as the CLI names them.
struct Model {
  netlists::LoadedNetlist net;
  solvers::DescriptorSystem sys;
  std::string input_kind;  // "signal" or "parameter"
  std::string operating_point;
  std::string input_unit, output_unit;  // SI (input: a parameter's declared unit, "" for a signal)
  core::Network::Probe output_probe{};
};

Model Build(const LinearArguments& a) {
  Model m{netlists::LoadNetlistFile(a.netlist, a.overrides, DefaultRegistry()), {}, "", "steady"};
  solvers::LinearRequest request{a.input, a.output, -1.0, WithFlags(m.net.simulation, a.settings)};
  if (a.at != "steady") {
    request.at = ParseQuantityArgument("--at", a.at, "s");
    m.operating_point = "t = " + a.at;
  }
  const auto reload = [&a](const netlists::Override& extra) {
    std::vector<netlists::Override> over = a.overrides;
    over.push_back(extra);
    return netlists::LoadNetlistFile(a.netlist, over, DefaultRegistry());
  };
  solvers::LinearModel lm = solvers::BuildLinearModel(m.net, request, reload);
  for (const std::string& w : lm.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  m.sys = std::move(lm.sys);
  m.input_kind = lm.input_kind;
  m.input_unit = lm.input_unit;
  m.output_unit = lm.output_unit;
  m.output_probe = lm.output_probe;
  return m;
}

void WriteTriplets(std::FILE* f, const char* name, int rows, int cols,
                   const std::vector<std::tuple<int, int, double>>& t) {
  std::fprintf(f, "  \"%s\": {\"rows\": %d, \"cols\": %d, \"triplets\": [", name, rows, cols);
  for (size_t k = 0; k < t.size(); ++k) {
    std::fprintf(f, "%s[%d, %d, %.17g]", k ? ", " : "", std::get<0>(t[k]), std::get<1>(t[k]), std::get<2>(t[k]));
  }
  std::fprintf(f, "]},\n");
}

}  // namespace

int Linearize(const std::vector<std::string>& args) {
  LinearArguments a;
  if (!ParseArguments("linearize", args, a)) return 0;
  const Model m = Build(a);
  const solvers::DescriptorSystem& s = m.sys;
  const core::Network& net = *m.net.network;
  std::vector<solvers::Pole> poles;
  const bool with_poles = s.n <= a.max_pole_states;
  if (with_poles) poles = solvers::Poles(s);

  std::vector<std::tuple<int, int, double>> E, A, B, C, Cd;
  for (int j = 0; j < s.n; ++j) {
    for (auto k = s.col_ptr[j]; k < s.col_ptr[j + 1]; ++k) {
      const int r = static_cast<int>(s.row_index[k]);
      if (s.E[k] != 0.0) E.emplace_back(r, j, s.E[k]);
      if (s.A[k] != 0.0) A.emplace_back(r, j, s.A[k]);
    }
    if (s.B[0][j] != 0.0) B.emplace_back(j, 0, s.B[0][j]);
    if (s.C[0][j] != 0.0) C.emplace_back(0, j, s.C[0][j]);
    if (s.C_dot[0][j] != 0.0) Cd.emplace_back(0, j, s.C_dot[0][j]);
  }
  std::optional<solvers::AtomicFile> file;
  std::FILE* f = stdout;
  if (!a.out_file.empty()) {
    file.emplace(a.out_file);
    f = file->get();
  }
  std::fprintf(f, "{\n  \"netlist\": %s,\n  \"operating_point\": %s,\n  \"t\": %s,\n  \"n\": %d,\n",
               JsonString(a.netlist).c_str(), JsonString(m.operating_point).c_str(), JsonNumber(s.t).c_str(), s.n);
  std::fprintf(f, "  \"form\": \"E dx/dt = A x + B u, y = C x + C_dot dx/dt + D u; x, u, y deviations from the "
                  "operating point; E = dF/dy', A = -dF/dy\",\n");
  std::fprintf(f, "  \"input\": {\"name\": %s, \"kind\": \"%s\"},\n  \"output\": {\"name\": %s},\n",
               JsonString(a.input).c_str(), m.input_kind.c_str(), JsonString(a.output).c_str());
  std::fprintf(f, "  \"states\": [");
  for (int j = 0; j < s.n; ++j) {
    std::fprintf(f, "%s{\"name\": %s, \"differential\": %s, \"value\": %s}", j ? ", " : "",
                 JsonString(net.variable_names()[j]).c_str(), net.differential()[j] != 0.0 ? "true" : "false",
                 JsonNumber(s.y[j]).c_str());
  }
  std::fprintf(f, "],\n");
  WriteTriplets(f, "E", s.n, s.n, E);
  WriteTriplets(f, "A", s.n, s.n, A);
  WriteTriplets(f, "B", s.n, 1, B);
  WriteTriplets(f, "C", 1, s.n, C);
  WriteTriplets(f, "C_dot", 1, s.n, Cd);
  std::fprintf(f, "  \"D\": [[%s]],\n", JsonNumber(s.D[0][0]).c_str());
  if (with_poles) {
    std::fprintf(f, "  \"poles\": [");
    for (size_t k = 0; k < poles.size(); ++k) {
      std::fprintf(f, "%s\n    {\"re\": %s, \"im\": %s, \"f_n_Hz\": %s, \"zeta\": %s}", k ? "," : "",
                   JsonNumber(poles[k].p.real()).c_str(), JsonNumber(poles[k].p.imag()).c_str(),
                   JsonNumber(poles[k].f_n).c_str(), JsonNumber(poles[k].zeta).c_str());
    }
    std::fprintf(f, "\n  ]\n}\n");
  } else {
    std::fprintf(f, "  \"poles\": null,\n  \"poles_skipped\": \"%d states > --max-pole-states %d\"\n}\n", s.n,
                 a.max_pole_states);
  }
  if (file) {
    file->Commit();
    std::fprintf(stderr, "%s: %d states linearised at %s, %zu finite poles; wrote %s\n", m.net.name.c_str(), s.n,
                 m.operating_point.c_str(), poles.size(), a.out_file.c_str());
  }
  return 0;
}

namespace {

/// The gain's unit and its factor from SI: output per input, each in its display unit if given.
struct GainUnit {
  std::string text;     // "bar per 1 % of u.y", "Pa per unit of u.y"
  double factor = 1.0;  // G(display) = factor G(SI)
};

GainUnit DisplayGain(const Model& m, const LinearArguments& a) {
  GainUnit g;
  std::string out = m.output_unit;
  if (!a.output_unit.empty()) {
    const std::string si = m.net.network->ProbeUnit(m.output_probe);
    try {
      g.factor /= core::DisplayScale(a.output_unit, si) / (out.empty() || out == si ? 1.0 : core::DisplayScale(out, si));
    } catch (const core::InputError& e) {
      throw core::InputError("--output " + a.output + ":" + a.output_unit + ": " + e.what());
    }
    out = a.output_unit;
  }
  std::string in = m.input_unit;
  if (!a.input_unit.empty()) {
    try {
      g.factor *= core::DisplayScale(a.input_unit, m.input_unit);
    } catch (const core::InputError& e) {
      throw core::InputError("--input " + a.input + ":" + a.input_unit + ": " + e.what());
    }
    in = a.input_unit;
  }
  g.text = (out.empty() ? "unit of " + a.output : out) + " per " + (in.empty() ? "unit of " : "1 " + in + " of ") + a.input;
  return g;
}

void PlotBode(const LinearArguments& a, const GainUnit& gain) {
  solvers::Figure fig;
  fig.title = a.title.empty() ? a.input + " -> " + a.output : a.title;
  fig.xlabel = "f [Hz]";
  fig.logx = true;
  fig.panel_height = 360;
  fig.panels.push_back({"", "magnitude [dB re 1 " + gain.text + "]", {{a.out_file, 1, 3, 1.0, 1.0, "magnitude"}}});
  fig.panels.push_back({"", "phase [deg]", {{a.out_file, 1, 4, 1.0, 1.0, "phase"}}});
  const std::string failed = solvers::DrawFigure(fig, a.plot);
  if (!failed.empty()) throw core::SolverError("--plot: " + failed);
  std::fprintf(stderr, "wrote %s\n", a.plot.c_str());
}

}  // namespace

int FrequencyResponse(const std::vector<std::string>& args) {
  LinearArguments a;
  if (!ParseArguments("freqresp", args, a)) return 0;
  const Model m = Build(a);
  const GainUnit gain = DisplayGain(m, a);
  const std::vector<double> f = a.f_list.empty() ? solvers::LogFrequencies(*a.f_min, *a.f_max, a.points) : a.f_list;
  const auto G = solvers::FrequencyResponse(m.sys, f);
  std::vector<solvers::Complex> g;
  for (const auto& gf : G) g.push_back(gain.factor * gf[0][0]);
  const std::vector<double> phase = solvers::UnwrappedPhaseDeg(g);
  {
    solvers::AtomicFile csv(a.out_file);
    const std::string u = gain.text;
    std::fprintf(csv.get(), "f_Hz [Hz],magnitude [%s],magnitude_dB [dB re 1 %s],phase_deg [deg],real [%s],imag [%s]\n",
                 u.c_str(), u.c_str(), u.c_str(), u.c_str());
    for (size_t i = 0; i < f.size(); ++i) {
      const double mag = std::abs(g[i]);
      std::fprintf(csv.get(), "%.10g,%.12g,%.12g,%.10g,%.12g,%.12g\n", f[i], mag, 20.0 * std::log10(mag), phase[i],
                   g[i].real(), g[i].imag());
    }
    csv.Commit();
  }
  std::fprintf(stderr, "%s: %s -> %s at %s, %d states, %zu frequencies %g..%g Hz; wrote %s\n", m.net.name.c_str(),
               a.input.c_str(), a.output.c_str(), m.operating_point.c_str(), m.sys.n, f.size(), f.front(), f.back(),
               a.out_file.c_str());
  if (!a.plot.empty()) PlotBode(a, gain);
  return 0;
}

}  // namespace hydromech::cli
