// Samples for the generic component tests (component_samples.hpp): lines components.
#include "component_samples.hpp"
#include "components/hydraulic/line_math.hpp"
#include "components/hydraulic/lumped_line.hpp"
#include "components/hydraulic/modal_line.hpp"

namespace hydromech::testing {

namespace {

namespace line = hydraulic::line;

/// A line of length L [m] and inner diameter d [m].
Sample Line(double L, double d) { return Sample().Set(line::kLength, L).Set(line::kDiameter, d); }

}  // namespace

SampleMap LineSamples() {
  using hydraulic::LumpedLine;
  using hydraulic::ModalLine;
  return {
      Samples<ModalLine>({
          Line(10.0, 0.01).Set(ModalLine::kN, 3),
          Line(10.0, 0.01)
              .Set(ModalLine::kN, 2)
              .Set(ModalLine::kEndCompliance, 1)
              .Set(ModalLine::kForm, "QP")
              .Set(ModalLine::kFriction, "linear"),
          Line(10.0, 0.01).Set(ModalLine::kN, 3).Set(ModalLine::kEndCompliance, 1).Set(ModalLine::kForm, "PP"),
          Line(10.0, 0.01).Set(ModalLine::kN, 2).Set(ModalLine::kForm, "QQ").Set(ModalLine::kFriction, "lossless"),
          Sample()
              .Set(line::kLength, 5.0)
              .Set(line::kRadius, 0.004)
              .Set(ModalLine::kN, 3)
              .Set(line::kBulkModulus, 1.2e9)
              .Set(ModalLine::kForm, "QQ"),
      }),
      Samples<LumpedLine>({
          Line(10.0, 0.01).Set(LumpedLine::kN, 3),
          Line(10.0, 0.01)
              .Set(LumpedLine::kN, 3)
              .Set(line::kViscosity, 1e-7)
              .Set(LumpedLine::kForm, "PP")
              .Set(LumpedLine::kFriction, "turbulent"),
          Line(10.0, 0.01).Set(LumpedLine::kN, 2).Set(LumpedLine::kForm, "QQ").Set(LumpedLine::kUnsteady, "trikha"),
          Line(10.0, 0.01).Set(LumpedLine::kN, 2).Set(LumpedLine::kForm, "QP"),
      }),
  };
}

}  // namespace hydromech::testing
