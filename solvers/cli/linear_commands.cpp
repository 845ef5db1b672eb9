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
#include "solvers/linear_analysis.hpp"
#include "solvers/linear_model.hpp"
#include "solvers/output_file.hpp"

namespace hydromech::cli {

namespace {

struct LinearArguments {
  std::string netlist;
  std::string input, output;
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

LinearArguments ParseArguments(const std::string& command, const std::vector<std::string>& args) {
  LinearArguments a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw core::InputError(s + ": expects a value");
      return args[++i];
    };
    if (TakeSimulationFlag(args, i, a.settings)) {
      continue;
    } else if (s == "--input") {
      a.input = value();
    } else if (s == "--output") {
      a.output = value();
    } else if (s == "--at") {
      a.at = value();
    } else if (s == "-o" || s == "--out") {
      a.out_file = value();
    } else if (s == "--set") {
      a.overrides.push_back(netlists::ParseOverride(value()));
    } else if (command == "freqresp" && s == "--f-min") {
      a.f_min = ParseQuantityArgument(s, value(), "Hz");
    } else if (command == "freqresp" && s == "--f-max") {
      a.f_max = ParseQuantityArgument(s, value(), "Hz");
    } else if (command == "freqresp" && s == "--frequencies") {
      std::stringstream in(value());
      std::string item;
      while (std::getline(in, item, ',')) {
        const double f = ParseQuantityArgument(s, item, "Hz");
        if (!(f > 0.0)) throw core::InputError("--frequencies: " + item + " is not a positive frequency");
        a.f_list.push_back(f);
      }
    } else if (command == "freqresp" && s == "--points") {
      const double v = ParseQuantityArgument(s, value(), "1");
      if (!(v >= 2.0) || v != std::floor(v) || v > 1e6) throw core::InputError("--points: expected a whole number >= 2");
      a.points = static_cast<int>(v);
    } else if (command == "freqresp" && s == "--plot") {
      a.plot = value();
    } else if (command == "freqresp" && s == "--title") {
      a.title = value();
    } else if (command == "linearize" && s == "--max-pole-states") {
      const double v = ParseQuantityArgument(s, value(), "1");
      if (!(v >= 0.0) || v != std::floor(v)) throw core::InputError("--max-pole-states: expected a whole number");
      a.max_pole_states = static_cast<int>(v);
    } else if (!s.empty() && s[0] == '-') {
      throw core::InputError(command + ": unknown option " + s);
    } else if (a.netlist.empty()) {
      a.netlist = s;
    } else {
      throw core::InputError(command + ": unexpected argument " + s + " (one netlist)");
    }
  }
  if (a.netlist.empty()) throw core::InputError(command + ": missing NETLIST");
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
  return a;
}

/// The linearised system with one input and one output, as the CLI names them.
struct Model {
  netlists::LoadedNetlist net;
  solvers::DescriptorSystem sys;
  std::string input_kind;  // "signal" or "parameter"
  std::string operating_point;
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
  const LinearArguments a = ParseArguments("linearize", args);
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

int FrequencyResponse(const std::vector<std::string>& args) {
  const LinearArguments a = ParseArguments("freqresp", args);
  const Model m = Build(a);
  const std::vector<double> f = a.f_list.empty() ? solvers::LogFrequencies(*a.f_min, *a.f_max, a.points) : a.f_list;
  const auto G = solvers::FrequencyResponse(m.sys, f);
  std::vector<solvers::Complex> g;
  for (const auto& gf : G) g.push_back(gf[0][0]);
  const std::vector<double> phase = solvers::UnwrappedPhaseDeg(g);
  {
    solvers::AtomicFile csv(a.out_file);
    std::fprintf(csv.get(), "f_Hz,magnitude,magnitude_dB,phase_deg,real,imag\n");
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
  if (!a.plot.empty()) {
    const std::string title = a.title.empty() ? a.input + " -> " + a.output : a.title;
    std::string script;
    script += "set terminal pngcairo size 1000,800 font 'sans,10' noenhanced\n";
    script += "set output '" + a.plot + ".tmp'\n";
    script += "set datafile separator ','\nset grid\nset logscale x\nset key off\n";
    script += "set multiplot layout 2,1 title '" + title + "'\n";
    script += "set ylabel 'magnitude [dB]'\nplot '" + a.out_file + "' every ::1 using 1:3 with lines lw 1.5\n";
    script += "set ylabel 'phase [deg]'\nset xlabel 'f [Hz]'\nplot '" + a.out_file +
              "' every ::1 using 1:4 with lines lw 1.5\n";
    script += "unset multiplot\n";
    std::FILE* gp = ::popen("gnuplot 2>&1", "w");
    if (gp == nullptr) throw core::SolverError("--plot: cannot run gnuplot");
    std::fputs(script.c_str(), gp);
    const int status = ::pclose(gp);
    if (status != 0) throw std::runtime_error("--plot: gnuplot failed (is gnuplot installed?)");
    std::filesystem::rename(a.plot + ".tmp", a.plot);
    std::fprintf(stderr, "wrote %s\n", a.plot.c_str());
  }
  return 0;
}

}  // namespace hydromech::cli
