#pragma once
// Evaluating one component outside a network: construct it from parameter
// values (SI) and read its residual slots at given locals.
#include <gtest/gtest.h>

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

/// A parameter set the component rejects, with a message naming the JSON path.
template <typename C>
void ExpectRejected(const core::GivenValues& v, const std::string& message) {
  try {
    MakeComponent<C>(v);
    ADD_FAILURE() << "accepted; expected " << message;
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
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
