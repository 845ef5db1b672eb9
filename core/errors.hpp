#pragma once
// Error types shared by every layer. Each carries a message that names the
// place (a JSON path, an instance, a variable) so the CLI can print it as is.
#include <stdexcept>
#include <string>

namespace hydromech::core {

/// Bad input: netlist, parameter value, unit, CLI argument. CLI exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// The DAE could not be solved (initialisation, step failure). CLI exit code 3.
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

/// A bug of ours, found by a check (a component's declaration or pattern). CLI exit code 1.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

}  // namespace hydromech::core
