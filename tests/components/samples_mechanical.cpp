// Samples for the generic component tests (component_samples.hpp): mechanical components.
#include "component_samples.hpp"
#include "components/mechanical/brake_lining.hpp"
#include "components/mechanical/damper.hpp"
#include "components/mechanical/disc_spring_stack.hpp"
#include "components/mechanical/fixed.hpp"
#include "components/mechanical/force_source.hpp"
#include "components/mechanical/friction.hpp"
#include "components/mechanical/gap.hpp"
#include "components/mechanical/hard_stop.hpp"
#include "components/mechanical/inertia.hpp"
#include "components/mechanical/mass.hpp"
#include "components/mechanical/spring.hpp"
#include "components/mechanical/torque_source.hpp"

namespace hydromech::testing {

using mechanical::BrakeLining;
using mechanical::Damper;
using mechanical::DiscSpringStack;
using mechanical::Fixed;
using mechanical::ForceSource;
using mechanical::Friction;
using mechanical::Gap;
using mechanical::HardStop;
using mechanical::Inertia;
using mechanical::Mass;
using mechanical::Spring;
using mechanical::TorqueSource;

namespace {

// Table 4.4: the caliper's stack of 9 discs.
Sample Table44Stack() {
  return Sample()
      .Set(DiscSpringStack::kDo, 0.125)
      .Set(DiscSpringStack::kDi, 0.064)
      .Set(DiscSpringStack::kH0, 2.6e-3)
      .Set(DiscSpringStack::kT, 8e-3)
      .Set(DiscSpringStack::kNd, 9.0);
}

}  // namespace

SampleMap MechanicalSamples() {
  return {
      Samples<Fixed>({Sample().Set(Fixed::kS0, 0.01)}),
      Samples<Mass>({Sample().Set(Mass::kM, 43.0)}),
      Samples<Spring>({Sample().Set(Spring::kC, 5e6).Set(Spring::kSRel0, 1e-3)}),
      Samples<Damper>({Sample().Set(Damper::kD, 1e3)}),
      Samples<ForceSource>({Sample().Set(ForceSource::kF, 100.0)}),
      Samples<TorqueSource>({Sample().Set(TorqueSource::kTau, 100.0)}),
      Samples<DiscSpringStack>({Table44Stack().Set(DiscSpringStack::kFPre, 75.6e3),
                                Table44Stack()  // edge friction, the tanh direction
                                    .Set(DiscSpringStack::kSPre, 1e-3)
                                    .Set(DiscSpringStack::kWR, 0.04)
                                    .Set(DiscSpringStack::kVEps, 1e-3)
                                    .Set(DiscSpringStack::kFrictionModel, "tanh"),
                                Table44Stack()  // edge friction, the hysteresis state
                                    .Set(DiscSpringStack::kSPre, 1e-3)
                                    .Set(DiscSpringStack::kWR, 0.04)
                                    .Set(DiscSpringStack::kVEps, 1e-3)}),
      Samples<BrakeLining>({Sample().Set(BrakeLining::kFPre, 75.6e3), Sample().Set(BrakeLining::kEpsPre, 0.0)}),
      Samples<HardStop>({Sample().Set(HardStop::kK, 1e10).Set(HardStop::kSStop, -1e-3).Set(HardStop::kD, 1e5),
                         Sample().Set(HardStop::kK, 1e8).Set(HardStop::kSide, 1.0)}),
      Samples<Gap>({Sample().Set(Gap::kPlay, 2e-3).Set(Gap::kK, 1e9).Set(Gap::kD, 1e4)}),
      Samples<Friction>({Sample()
                             .Set(Friction::kFc, 500.0)
                             .Set(Friction::kVEps, 1e-3)
                             .Modes(Friction::kState, {-1.0, 0.0, 1.0, kNaN})
                             .Modes(Friction::kAnchor, {-2e-3, 0.0, 2e-3})
                             .Unguarded(Friction::kAnchor),
                         Sample()
                             .Set(Friction::kFc, 500.0)
                             .Set(Friction::kFs, 600.0)
                             .Set(Friction::kKStick, 2e5)
                             .Set(Friction::kDStick, 1e4)
                             .Modes(Friction::kState, {-1.0, 0.0, 1.0, kNaN})
                             .Modes(Friction::kAnchor, {-2e-3, 0.0, 2e-3})
                             .Unguarded(Friction::kAnchor)}),
      Samples<Inertia>({Sample().Set(Inertia::kJ, 10.0)}),
  };
}

}  // namespace hydromech::testing
