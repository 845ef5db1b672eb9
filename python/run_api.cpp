// hydromech.load, Netlist.run, the settings, the catalogue (docs/python.md).
#include <dlfcn.h>

#include <chrono>
#include <filesystem>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "netlists/catalog.hpp"
#include "netlists/library_dir.hpp"
#include "netlists/result_columns.hpp"
#include "solvers/results/result_writer.hpp"
#include "python/module_api.hpp"
#include "python/settings.hpp"
#include "solvers/transient.hpp"

#ifndef HYDROMECH_MODULE_TO_LIBRARY
#define HYDROMECH_MODULE_TO_LIBRARY ""
#endif

namespace hydromech::python {

namespace {

/// Raised from the progress callback when Python has a pending KeyboardInterrupt.
struct Interrupted {};

/// Checks for Ctrl-C every 0.1 s of a run (with the GIL taken for the check only).
class InterruptCheck {
 public:
  void operator()(double) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Interrupted{};
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string Selection(const py::object& outputs) {
  if (outputs.is_none()) return "";
  if (py::isinstance<py::str>(outputs)) return outputs.cast<std::string>();
  std::string joined;
  for (const py::handle item : outputs) {
    if (!py::isinstance<py::str>(item)) throw core::InputError("outputs: expected names (strings), got " + py::repr(item).cast<std::string>());
    joined += (joined.empty() ? "" : ",") + item.cast<std::string>();
  }
  if (joined.empty()) throw core::InputError("outputs: an empty list (None gives the netlist's outputs)");
  return joined;
}

py::array_t<double> Array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict StatsDict(const solvers::SolverStats& s) {
  py::dict d;
  for (const solvers::StatField& f : solvers::StatFields(s)) {
    d[f.name] = f.count ? py::object(py::int_(static_cast<long long>(f.value))) : py::object(py::float_(f.value));
  }
  return d;
}

std::filesystem::path ModuleDir() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&ModuleDir), &info) == 0 || info.dli_fname == nullptr) return {};
  return std::filesystem::absolute(info.dli_fname).parent_path();
}

}  // namespace

py::array_t<double> Result::Column(const std::string& name) const {
  if (name == "time") return time;
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return columns[k];
  }
  std::string list = "time";
  for (const std::string& n : names) list += ", " + n;
  throw py::key_error("'" + name + "': not a column of this result (" + list + ")");
}

Netlist Load(const std::string& path, const py::object& set) {
  Netlist n{std::filesystem::absolute(path).string(), {}, nullptr, std::make_shared<std::mutex>()};
  if (!set.is_none()) {
    const py::object dumps = py::module_::import("json").attr("dumps");
    for (const auto& [key, value] : set.cast<py::dict>()) {
      const std::string text = py::isinstance<py::str>(value) ? value.cast<std::string>() : dumps(value).cast<std::string>();
      n.overrides.push_back({py::str(key).cast<std::string>(), text});
    }
  }
  py::gil_scoped_release free;
  n.net = std::make_shared<const netlists::LoadedNetlist>(netlists::LoadNetlistFile(n.path, n.overrides, DefaultRegistry()));
  return n;
}

Result Run(const Netlist& n, const py::object& outputs, const py::kwargs& settings) {
  const netlists::LoadedNetlist& net = *n.net;
  const solvers::SimulationOptions opt = WithSettings(net.simulation, settings);
  const netlists::ResultColumns cols = netlists::SelectColumns(net, Selection(outputs));
  std::vector<double> t;
  std::vector<std::vector<double>> values(cols.names.size());
  const auto row = [&](double time, const double* y, const double* yp, const core::Discrete& d) {
    t.push_back(time);
    for (size_t k = 0; k < cols.probes.size(); ++k) {
      values[k].push_back(cols.scales[k] * net.network->Evaluate(cols.probes[k], time, y, yp, &d));
    }
  };
  solvers::SolverStats stats;
  try {
    py::gil_scoped_release free;
    const std::lock_guard<std::mutex> lock(*n.busy);
    stats = solvers::Simulate(*net.network, opt, row, InterruptCheck());
  } catch (const Interrupted&) {
    throw py::error_already_set();
  }
  Result r{net.name, Array(t), cols.names, {}, {}, StatsDict(stats), stats.warnings};
  r.units["time"] = "s";
  for (size_t k = 0; k < cols.names.size(); ++k) {
    r.columns.push_back(Array(values[k]));
    r.units[py::str(cols.names[k])] = cols.units[k];
  }
  return r;
}

py::dict SimulationDict(const solvers::SimulationOptions& o) {
  py::dict d;
  for (const solvers::SimulationOption& e : solvers::SimulationOptionTable()) {
    if (e.kind == solvers::SimulationOption::Kind::kReal) d[e.key] = o.*e.real;
    if (e.kind == solvers::SimulationOption::Kind::kSwitch) d[e.key] = o.*e.on;
    if (e.kind == solvers::SimulationOption::Kind::kInit) d[e.key] = o.init == solvers::InitMode::kSteady ? "steady" : "given";
  }
  return d;
}

py::list Probes(const Netlist& n) {
  py::list out;
  for (const core::Network::ProbeEntry& p : n.net->network->ListProbes()) {
    out.append(py::dict(py::arg("name") = p.name, py::arg("unit") = p.unit, py::arg("kind") = p.kind,
                        py::arg("doc") = p.doc));
  }
  return out;
}

py::object Components() {
  const std::string lib = netlists::FindLibraryDir(ModuleDir(), HYDROMECH_MODULE_TO_LIBRARY);
  return py::module_::import("json").attr("loads")(netlists::CatalogJson(DefaultRegistry(), lib));
}

py::list SimulationSettings() {
  static const char* kinds[] = {"real", "init", "switch"};
  py::list out;
  for (const solvers::SimulationOption& e : solvers::SimulationOptionTable()) {
    out.append(py::dict(py::arg("key") = e.key, py::arg("unit") = e.unit, py::arg("kind") = kinds[static_cast<int>(e.kind)],
                        py::arg("help") = e.help, py::arg("flag") = e.flag));
  }
  return out;
}

}  // namespace hydromech::python
