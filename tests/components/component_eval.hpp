#pragma once
// Evaluating one component outside a network: construct it from parameter
// values (SI) and read its residual slots at given locals.
#include <string>
#include <vector>

#include "core/component.hpp"

namespace hydromech::testing {

/// A component of type C built from the given values (defaults and bounds
/// applied as the loader would). Physical ports count as connected; optional
/// signal inputs stay unconnected (call SetConnected to use them).
template <typename C>
C MakeComponent(const core::GivenValues& values, const core::Fluid& fluid = core::Fluid{}) {
  const core::Parameters params = core::BuildParameters(C::kDeclaration, "c", "components.c", values, fluid);
  C c(params);
  for (int p = 0; p < c.num_ports(); ++p) {
    if (core::IsPhysical(C::kDeclaration.ports[p].domain)) c.SetConnected(p, true);
  }
  return c;
}

/// The residual slots at locals y and y' (missing trailing entries are zero).
inline std::vector<double> Residual(const core::ComponentBase& c, std::vector<double> y, std::vector<double> yp = {},
                                    double t = 0.0) {
  y.resize(c.num_locals(), 0.0);
  yp.resize(c.num_locals(), 0.0);
  std::vector<double> f(c.num_locals(), 0.0);
  c.EvalResidual(t, false, nullptr, y.data(), yp.data(), f.data());
  return f;
}

}  // namespace hydromech::testing
