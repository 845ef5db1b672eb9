#pragma once
// Helpers shared by the tests: netlists from text, running the CLI.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "netlists/loader.hpp"
#include "solvers/transient.hpp"

namespace hydromech::testing {

inline netlists::LoadedNetlist Load(const std::string& json, const std::vector<netlists::Override>& overrides = {}) {
  return netlists::LoadNetlistText(json, "test.json", overrides, DefaultRegistry(), HYDROMECH_SOURCE_DIR);
}

/// Output columns of a simulation: column k at output time i.
struct Trajectory {
  std::vector<double> t;
  std::vector<std::vector<double>> columns;
  const std::vector<double>& operator[](size_t k) const { return columns[k]; }
};

inline Trajectory Simulate(const netlists::LoadedNetlist& net, solvers::SimulationOptions opt,
                           solvers::SolverStats* stats = nullptr) {
  Trajectory tr;
  tr.columns.resize(net.probes.size());
  const auto sink = [&](double t, const double* y, const double* yp, const core::Discrete& d) {
    tr.t.push_back(t);
    for (size_t k = 0; k < net.probes.size(); ++k) tr.columns[k].push_back(net.outputs[k].scale * net.network->Evaluate(net.probes[k], t, y, yp, &d));
  };
  solvers::SolverStats s = solvers::Simulate(*net.network, opt, sink);
  if (stats) *stats = s;
  return tr;
}

/// The same run on the whole network (`--no-reduce`) and with the reduction (the default).
struct WholeAndReduced {
  Trajectory whole, reduced;
  solvers::SolverStats whole_stats, reduced_stats;
};
inline WholeAndReduced SimulateWholeAndReduced(const netlists::LoadedNetlist& net, solvers::SimulationOptions opt) {
  WholeAndReduced r;
  opt.reduce = false;
  r.whole = Simulate(net, opt, &r.whole_stats);
  opt.reduce = true;
  r.reduced = Simulate(net, opt, &r.reduced_stats);
  return r;
}

inline solvers::SimulationOptions OptionsOf(const netlists::LoadedNetlist& net) { return net.simulation; }

struct CliResult {
  int exit_code;
  std::string out;  // stdout and stderr together
};

/// Runs the shell command in dir and captures its output.
inline CliResult RunCommand(const std::string& command, const std::string& dir = ".") {
  const std::string cmd = "cd '" + dir + "' && " + command + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  CliResult r{-1, ""};
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs `hydromech ARGS` in dir and captures its output.
inline CliResult RunCli(const std::string& args, const std::string& dir = ".") {
  return RunCommand("'" + std::string(HYDROMECH_CLI) + "' " + args, dir);
}

/// A fresh temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "hydromech-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  /// The text of a file in the directory ("" if there is none).
  std::string Read(const std::string& name) const {
    std::ifstream in(path_ + "/" + name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string path_;
};

inline std::vector<std::vector<double>> ReadCsv(const std::string& path, std::string* header = nullptr) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace hydromech::testing
