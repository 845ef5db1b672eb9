#pragma once
// `hydromech fit --compare-sensitivities`: the Jacobian of every experiment at the start values
// by forward sensitivities (IDAS) and by central differences of whole simulations, compared
// per parameter and column (the check of the fallback, and of the exact scheme).
#include <string>
#include <vector>

#include "netlists/fit_spec.hpp"
#include "solvers/fit/experiment_model.hpp"

namespace hydromech::solvers::fit {

/// The largest |forward - central| relative to the largest |forward| of each (experiment,
/// column, parameter), and each method's time, as a table.
std::string CompareSensitivities(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models);

}  // namespace hydromech::solvers::fit
