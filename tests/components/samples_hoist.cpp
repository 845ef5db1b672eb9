// Samples for the generic component tests (component_samples.hpp): the hoist components
// (the example double-skip friction hoist) and the rotational sensors.
#include "component_samples.hpp"
#include "components/hoist/conveyance.hpp"
#include "components/hoist/pulley.hpp"
#include "components/hoist/rigid_hoist.hpp"
#include "components/hoist/rope.hpp"
#include "components/hoist/tail_rope.hpp"
#include "components/sensor/angle.hpp"
#include "components/sensor/angular_velocity.hpp"

namespace hydromech::testing {

using hoist::Conveyance;
using hoist::Pulley;
using hoist::RigidHoist;
using hoist::Rope;
using hoist::TailRope;

namespace {

Sample SpecPulley() { return Sample().Set(Pulley::kJ, 3.0e5).Set(Pulley::kR, 2.0).Set(Pulley::kW0, 6.0); }

Sample SpecRope() {
  return Sample().Set(Rope::kN, 6.0).Set(Rope::kEA, 7.5e7).Set(Rope::kM, 6.5).Set(Rope::kL0, 1000.0);
}

Sample SpecRigidHoist() {
  return Sample()
      .Set(RigidHoist::kJ, 3.0e5)
      .Set(RigidHoist::kR, 2.0)
      .Set(RigidHoist::kM1, 55e3)
      .Set(RigidHoist::kM2, 25e3)
      .Set(RigidHoist::kNh, 6.0)
      .Set(RigidHoist::kMh, 6.5)
      .Set(RigidHoist::kL10, 100.0)
      .Set(RigidHoist::kL20, 1000.0)
      .Set(RigidHoist::kH, 1010.0);
}

}  // namespace

SampleMap HoistSamples() {
  return {
      Samples<Pulley>({SpecPulley().Range(Pulley::kT1, 0.1, 3.0).Range(Pulley::kT2, 0.1, 3.0),
                       SpecPulley()}),  // tensions of both signs: the floored margin
      Samples<Rope>({SpecRope().Set(Rope::kMHang, 55e3).Modes(Rope::kTaut, {0.0, 1.0, kNaN}),
                     SpecRope().Set(Rope::kC, 2e4).Set(Rope::kZeta, 0.0).Set(Rope::kLump, "bottom")}),
      Samples<Conveyance>({Sample().Set(Conveyance::kM, 25e3).Set(Conveyance::kPayload, 30e3)}),
      Samples<TailRope>({Sample()
                             .Set(TailRope::kN, 6.0)
                             .Set(TailRope::kM, 6.5)
                             .Set(TailRope::kH, 1010.0)
                             .Set(TailRope::kZ1, 100.0)
                             .Set(TailRope::kZ2, 1000.0)}),
      Samples<RigidHoist>({SpecRigidHoist().Set(RigidHoist::kNt, 6.0).Set(RigidHoist::kMt, 6.5),
                           SpecRigidHoist().Set(RigidHoist::kNt, 0.0)}),  // no tail ropes: unbalanced
      Samples<sensor::Angle>({Sample()}),
      Samples<sensor::AngularVelocity>({Sample()}),
  };
}

}  // namespace hydromech::testing
