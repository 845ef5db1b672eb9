#include "python/settings.hpp"

#include "core/errors.hpp"
#include "core/units.hpp"

namespace hydromech::python {

namespace py = pybind11;

double Quantity(const py::handle& value, const char* unit, const std::string& where) {
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    try {
      return core::ToSi(core::ParseQuantity(text), core::ParseUnit(unit), text);
    } catch (const core::InputError& e) {
      throw core::InputError(where + ": " + e.what());
    }
  }
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
    throw core::InputError(where + ": expected a number (SI) or a quantity such as \"250 ms\", got " +
                           py::repr(value).cast<std::string>());
  }
  return value.cast<double>();
}

namespace {

std::string Keys() {
  std::string keys;
  for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) keys += (keys.empty() ? "" : ", ") + std::string(o.key);
  return keys;
}

void Apply(solvers::SimulationOptions& options, const solvers::SimulationOption& o, const py::handle& value) {
  using Kind = solvers::SimulationOption::Kind;
  if (o.kind == Kind::kReal) solvers::SetReal(options, o, Quantity(value, o.unit, o.key), o.key);
  if (o.kind == Kind::kInit) {
    if (!py::isinstance<py::str>(value)) throw core::InputError(std::string(o.key) + ": expected \"steady\" or \"given\"");
    solvers::SetInit(options, value.cast<std::string>(), o.key);
  }
  if (o.kind == Kind::kSwitch) {
    if (!py::isinstance<py::bool_>(value)) throw core::InputError(std::string(o.key) + ": expected True or False");
    options.*o.on = value.cast<bool>();
  }
}

}  // namespace

solvers::SimulationOptions WithSettings(solvers::SimulationOptions options, const py::kwargs& settings) {
  for (const auto& [k, value] : settings) {
    const std::string key = py::str(k).cast<std::string>();
    const solvers::SimulationOption* found = nullptr;
    for (const solvers::SimulationOption& o : solvers::SimulationOptionTable()) {
      if (key == o.key) found = &o;
    }
    if (found == nullptr) throw core::InputError(key + ": not a simulation setting (" + Keys() + ")");
    Apply(options, *found, value);
  }
  solvers::Validate(options);
  return options;
}

double AtTime(const py::object& at) {
  if (py::isinstance<py::str>(at) && at.cast<std::string>() == "steady") return -1.0;
  return Quantity(at, "s", "at");
}

}  // namespace hydromech::python
