#pragma once
// The fit's results (docs/fitting.md) in OUT/: fit.json (estimates, standard errors,
// correlations, warnings, residual statistics, solver figures), fit.md (one page with the
// figures), fitted.json (the netlist as an "extends" of the original with the estimates),
// and per experiment <name>.csv (measured, fitted, residual at the measurement times) and
// <name>.png (measured against fitted, and the residuals).
#include <string>
#include <vector>

#include "netlists/fit_spec.hpp"
#include "solvers/fit/estimator.hpp"

namespace hydromech::solvers::fit {

/// Writes the files (each complete or not at all); returns their paths. A figure that gnuplot
/// cannot draw is left out with a line in `notes`.
std::vector<std::string> WriteFitReport(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models,
                                        const FitResult& result, const std::string& dir, std::vector<std::string>& notes);

/// A value in the spec's unit as a netlist writes it: "0.512 %", "4.51 L", "0.0166".
std::string WrittenValue(double si, const std::string& unit, double scale);
/// The fitted netlist's text: {"extends": <the netlist, relative to dir>, parameters, components}.
std::string FittedNetlist(const netlists::FitSpec& spec, const FitResult& result, const std::string& dir);

}  // namespace hydromech::solvers::fit
