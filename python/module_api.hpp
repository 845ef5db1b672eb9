#pragma once
// The Python module's functions over the libraries (docs/python.md); hydromech_module.cpp
// binds them. Computations run with the GIL released, one at a time per loaded netlist
// (the network's evaluation scratch is shared).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "netlists/loader.hpp"

namespace hydromech::python {

namespace py = pybind11;

/// hydromech.load(...): the netlist, its absolute path and its overrides (a parameter input
/// of linearize loads it again with one more).
struct Netlist {
  std::string path;
  std::vector<netlists::Override> overrides;
  std::shared_ptr<const netlists::LoadedNetlist> net;
  std::shared_ptr<std::mutex> busy;
};

/// Netlist.run(...): the columns as numpy arrays, in the result's (display) units.
struct Result {
  std::string netlist;
  py::array_t<double> time;
  std::vector<std::string> names;            // the output columns (without time)
  std::vector<py::array_t<double>> columns;  // one per name
  py::dict units;                            // "time" and every name -> its unit ("" a signal)
  py::dict stats;                            // solvers::StatFields
  std::vector<std::string> warnings;
  py::array_t<double> Column(const std::string& name) const;  // KeyError naming the columns
};

/// Netlist.linearize(...): E dx/dt = A x + B u, y = C x + C_dot dx/dt + D u (dense arrays).
struct LinearSystem {
  py::object E, A, B, C, C_dot, D;
  py::object x0, differential, poles;  // poles: complex, None above max_pole_states
  std::vector<std::string> states;
  double t = 0.0;
  std::string input, output, input_kind, operating_point;
  std::vector<std::string> warnings;
};

/// Netlist.freqresp(...): G(j 2 pi f) of the linearised system.
struct FrequencyResponse {
  py::object f, response, magnitude, magnitude_db, phase_deg;
  std::string input, output, operating_point;
};

/// `set`: None or a dict NAME -> value (a string as the CLI's --set takes it, else JSON).
Netlist Load(const std::string& path, const py::object& set);
/// `outputs`: None (the netlist's), a list of names or a comma-separated string, each NAME or
/// NAME:UNIT; `settings`: keys of solvers::SimulationOptionTable().
Result Run(const Netlist& n, const py::object& outputs, const py::kwargs& settings);
LinearSystem Linearize(const Netlist& n, const std::string& input, const std::string& output, const py::object& at,
                       int max_pole_states, const py::kwargs& settings);
FrequencyResponse FreqResp(const Netlist& n, const std::string& input, const std::string& output,
                           const py::object& f_min, const py::object& f_max, int points,
                           const py::object& frequencies, const py::object& at, const py::kwargs& settings);

/// The netlist's simulation settings, probes and parameters as Python objects.
py::dict SimulationDict(const solvers::SimulationOptions& o);
py::list Probes(const Netlist& n);
/// hydromech.components(): netlists::CatalogJson as Python lists and dicts.
py::object Components();
/// hydromech.simulation_settings(): the table's entries.
py::list SimulationSettings();

}  // namespace hydromech::python
