#pragma once
// Python keyword arguments as simulation settings (solvers::SimulationOptionTable()) and
// quantities: a number is SI, a string carries its unit ("250 ms").
#include <pybind11/pybind11.h>

#include <string>

#include "solvers/simulation_options.hpp"

namespace hydromech::python {

/// A number (SI) or a quantity string in `unit`'s dimension; errors start "where: ".
double Quantity(const pybind11::handle& value, const char* unit, const std::string& where);

/// The settings over the netlist's: each key a netlist "simulation" key (t_end, rtol, init,
/// reduce, ...); then solvers::Validate. Throws core::InputError naming the key.
solvers::SimulationOptions WithSettings(solvers::SimulationOptions options, const pybind11::kwargs& settings);

/// "steady" -> -1 (the steady state at t0), else a time.
double AtTime(const pybind11::object& at);

}  // namespace hydromech::python
