// The Python module `hydromech` (docs/python.md):
//   import hydromech
//   net = hydromech.load("netlists/reduced_brake_system.json", set={"PS": "150 bar"})
//   r = net.run(t_end=10, outputs=["p_brake:bar"]);  r["p_brake"], r.time, r.units, r.stats
//   net.linearize(input="u.y", output="p_brake"), net.freqresp(..., f_min=0.1, f_max=100)
//   hydromech.components()
// core::InputError -> hydromech.InputError (a ValueError), core::SolverError ->
// hydromech.SolverError (a RuntimeError), with the CLI's messages.
#include <pybind11/stl.h>

#include <algorithm>

#include "core/errors.hpp"
#include "python/module_api.hpp"

#ifndef HYDROMECH_VERSION
#define HYDROMECH_VERSION ""
#endif

namespace py = pybind11;
using namespace hydromech::python;

namespace {

void BindResults(py::module_& m) {
  py::class_<Result>(m, "Result", "A run's columns as numpy arrays, in the result's units (r.units).")
      .def("__getitem__", &Result::Column, py::arg("name"), "A column by name (\"time\" too).")
      .def("__contains__", [](const Result& r, const std::string& name) {
        return name == "time" || std::find(r.names.begin(), r.names.end(), name) != r.names.end();
      })
      .def("keys", [](const Result& r) { return r.names; }, "The output column names (without time).")
      .def_readonly("netlist", &Result::netlist)
      .def_readonly("time", &Result::time, "Output times [s].")
      .def_readonly("names", &Result::names, "The output column names (without time).")
      .def_readonly("units", &Result::units, "Column name -> unit (\"\" for a signal); \"time\": \"s\".")
      .def_readonly("stats", &Result::stats, "Solver statistics (steps, events, wall_seconds, ...).")
      .def_readonly("warnings", &Result::warnings)
      .def("__repr__", [](const Result& r) {
        return "<hydromech.Result " + r.netlist + ": " + std::to_string(r.time.size()) + " rows, " +
               std::to_string(r.names.size()) + " columns>";
      });
  py::class_<LinearSystem>(m, "LinearSystem",
                           "E dx/dt = A x + B u, y = C x + C_dot dx/dt + D u: deviations from the operating point.")
      .def_readonly("E", &LinearSystem::E).def_readonly("A", &LinearSystem::A).def_readonly("B", &LinearSystem::B)
      .def_readonly("C", &LinearSystem::C).def_readonly("C_dot", &LinearSystem::C_dot)
      .def_readonly("D", &LinearSystem::D)
      .def_readonly("x0", &LinearSystem::x0, "The operating point (SI), one value per state.")
      .def_readonly("differential", &LinearSystem::differential)
      .def_readonly("poles", &LinearSystem::poles, "Finite poles [1/s] sorted by |p| (None above max_pole_states).")
      .def_readonly("states", &LinearSystem::states).def_readonly("t", &LinearSystem::t)
      .def_readonly("input", &LinearSystem::input).def_readonly("output", &LinearSystem::output)
      .def_readonly("input_kind", &LinearSystem::input_kind)
      .def_readonly("operating_point", &LinearSystem::operating_point)
      .def_readonly("warnings", &LinearSystem::warnings);
  py::class_<FrequencyResponse>(m, "FrequencyResponse", "G(j 2 pi f), output per unit of input (SI).")
      .def_readonly("f", &FrequencyResponse::f, "Frequencies [Hz].")
      .def_readonly("response", &FrequencyResponse::response, "Complex G.")
      .def_readonly("magnitude", &FrequencyResponse::magnitude)
      .def_readonly("magnitude_db", &FrequencyResponse::magnitude_db, "20 log10 |G|.")
      .def_readonly("phase_deg", &FrequencyResponse::phase_deg, "Unwrapped phase [deg].")
      .def_readonly("input", &FrequencyResponse::input).def_readonly("output", &FrequencyResponse::output)
      .def_readonly("operating_point", &FrequencyResponse::operating_point);
}

void BindNetlist(py::module_& m) {
  py::class_<Netlist>(m, "Netlist", "A loaded netlist (hydromech.load).")
      .def_property_readonly("name", [](const Netlist& n) { return n.net->name; })
      .def_property_readonly("description", [](const Netlist& n) { return n.net->description; })
      .def_readonly("path", &Netlist::path)
      .def_property_readonly("outputs", [](const Netlist& n) {
        std::vector<std::string> names;
        for (const auto& o : n.net->outputs) names.push_back(o.name);
        return names;
      }, "The netlist's output names.")
      .def_property_readonly("parameters", [](const Netlist& n) {
        py::dict d;
        for (const auto& [name, q] : n.net->parameters) d[py::str(name)] = q.si;
        return d;
      }, "The netlist's parameters after the overrides, SI.")
      .def_property_readonly("simulation", [](const Netlist& n) { return SimulationDict(n.net->simulation); },
                             "The netlist's simulation settings (SI).")
      .def("probes", &Probes, "Every probe name with its SI unit and kind (the outputs a run may ask for).")
      .def("run", &Run, py::arg("outputs") = py::none(),
           "run(outputs=None, **settings) -> Result; settings: hydromech.simulation_settings() keys")
      .def("linearize", &Linearize, py::arg("input"), py::arg("output"), py::arg("at") = "steady",
           py::arg("max_pole_states") = 3000, "linearize(input, output, at=\"steady\", **settings) -> LinearSystem")
      .def("freqresp", &FreqResp, py::arg("input"), py::arg("output"), py::arg("f_min") = py::none(),
           py::arg("f_max") = py::none(), py::arg("points") = 400, py::arg("frequencies") = py::none(),
           py::arg("at") = "steady", "freqresp(input, output, f_min, f_max, points=400, frequencies=None, "
                                     "at=\"steady\", **settings) -> FrequencyResponse")
      .def("__repr__", [](const Netlist& n) { return "<hydromech.Netlist " + n.net->name + " (" + n.path + ")>"; });
}

}  // namespace

PYBIND11_MODULE(hydromech, m) {
  m.doc() = "hydromech: acausal hydraulic and mechanical networks (docs/python.md)";
  m.attr("__version__") = HYDROMECH_VERSION;
  py::register_exception<hydromech::core::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<hydromech::core::SolverError>(m, "SolverError", PyExc_RuntimeError);
  BindResults(m);
  BindNetlist(m);
  m.def("load", &Load, py::arg("path"), py::arg("set") = py::none(),
        "load(path, set={NAME: VALUE}) -> Netlist; VALUE as --set takes it (\"150 bar\") or JSON-able");
  m.def("components", &Components, "Every component type and library subcircuit: ports, parameters, variables.");
  m.def("simulation_settings", &SimulationSettings, "The settings run, linearize and freqresp accept.");
}
