#pragma once
// Arithmetic on netlist parameters with dimensions: "2*N", "PS*0.82", "(Do-Di)/2",
// "t_estop + 0.2 s" (a number may carry one unit symbol; a name after a number is a unit),
// "max(4, ceil(L/(2 m)))".
#include <functional>
#include <optional>
#include <string>

#include "core/units.hpp"

namespace hydromech::netlists {

/// Looks a name up; nullopt if there is no such parameter.
using NameLookup = std::function<std::optional<core::Quantity>(const std::string&)>;

/// Evaluates + - * / ^, parentheses and the functions min(a, b, ...), max(a, b, ...),
/// ceil(x), floor(x), round(x) (of a dimensionless x) over numbers and names, tracking
/// dimensions (a bare number is dimension-free). Throws core::InputError with a
/// message without location (the caller prefixes the JSON path).
core::Quantity EvaluateExpression(const std::string& text, const NameLookup& lookup);

/// A quantity string ("1 kN", "0.5") or else an expression over the names ("t_estop + 0.2 s").
core::Quantity EvaluateQuantityOrExpression(const std::string& text, const NameLookup& lookup);

}  // namespace hydromech::netlists
