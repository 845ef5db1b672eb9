#pragma once
// Preload of a compression element (disc spring stack, brake lining): given
// either as the initial deflection or as the force it must give at zero flange
// displacement. The force laws are the components' own templates; Newton takes
// their exact derivative from a one-direction dual number.
#include <cmath>
#include <string>

#include "core/component.hpp"

namespace hydromech::mechanical {

/// Solves force(x) = target for x in [lo, hi], force increasing there and
/// force(lo) <= target <= force(hi): Newton steps, bisection where a step would leave the bracket.
template <typename Force>
double SolveIncreasing(const Force& force, double target, double lo, double hi) {
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    core::Dual<1> xd(x);
    xd.d[0] = 1.0;
    const core::Dual<1> r = force(xd) - target;
    if (r.v == 0.0) return x;
    (r.v < 0.0 ? lo : hi) = x;
    double next = r.d[0] > 0.0 ? x - r.v / r.d[0] : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * std::max(std::abs(x), hi - lo) || hi - lo <= 1e-15 * std::abs(x)) return next;
    x = next;
  }
  return x;
}

/// The preload deflection from the parameter `deflection` (given directly) or `force`
/// (solved on [lo, hi] by SolveIncreasing); 0 when neither is given. The declaration
/// says "at most one of the two" (core::OneOf({{deflection}, {force}}).Optional()); this
/// only computes, and fails when the force is not reachable in [lo, hi] (`limit` says why).
template <typename Force>
double PreloadDeflection(const core::Parameters& p, const core::RealParam& deflection,
                         const core::RealParam& force_param, const Force& force, double lo, double hi,
                         const std::string& limit) {
  if (!p.Given(force_param)) return p.GetOr(deflection, 0.0);
  const double target = p.Get(force_param);
  if (target == 0.0) return 0.0;
  const double largest = core::Value(force(core::Dual<1>(hi)));
  if (target > largest) {
    p.Fail(force_param,
           std::to_string(target) + " N is beyond the largest force " + std::to_string(largest) + " N (" + limit + ")");
  }
  return SolveIncreasing(force, target, lo, hi);
}

}  // namespace hydromech::mechanical
