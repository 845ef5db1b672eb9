#pragma once
// Forward sensitivities (IDAS) against central differences of whole simulations: the check of
// the exact scheme and of the fallback. `hydromech fit --compare-sensitivities` prints it; the
// default "sensitivities": "auto" decides by it, per experiment, at the start values.
// Forward sensitivities neglect the jump terms of events where y' jumps (stick-slip friction,
// a valve snapping open: solvers/sensitivity.hpp); where an experiment has such events, its
// forward Jacobian disagrees and the fit takes central differences there.
#include <string>
#include <vector>

#include "netlists/fit_spec.hpp"
#include "solvers/fit/experiment_model.hpp"

namespace hydromech::solvers::fit {

/// Largest relative disagreement accepted for "auto" to keep forward sensitivities. Central
/// differences at rtol 1e-6 are themselves only good to a few per cent where a parameter moves
/// the outputs little (the air content R: cbrt(rtol) steps against the runs' tolerance noise);
/// what the check is for is a disagreement of order one (an impact, stick-slip: docs/fitting.md).
inline constexpr double kAutoAgreement = 0.1;

/// Per column and parameter: max |forward - central| / max |forward| over the column's points.
struct Disagreement {
  std::vector<std::vector<double>> relative;  // [column][parameter]
  std::vector<std::vector<double>> largest;   // max |forward|
  double forward_seconds = 0.0, central_seconds = 0.0;
  long forward_steps = 0, central_steps = 0;
  double worst = 0.0;
  int worst_column = 0, worst_parameter = 0;
  Prediction forward, central;  // the two predictions compared
};
Disagreement CompareOne(const ExperimentModel& m, const std::vector<double>& theta);

/// The table of CompareOne for every experiment at the start values.
std::string CompareSensitivities(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models);

struct MethodChoice {
  std::vector<netlists::SensitivityMethod> methods;  // per experiment: kForward or kCentralDifferences
  std::vector<std::string> notes;                    // why an experiment left forward sensitivities
  /// "auto": the chosen method's prediction at theta, per experiment (the fit's first Jacobian),
  /// its values those of the plain run (the central differences' centre); empty otherwise.
  std::vector<Prediction> at_theta;
};
/// The spec's method for every experiment, or for "auto" each experiment's by CompareOne at theta.
MethodChoice ChooseMethods(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models,
                           const std::vector<double>& theta);

}  // namespace hydromech::solvers::fit
