// Samples for the generic component tests (component_samples.hpp): hydraulic components.
#include "component_samples.hpp"
#include "components/hydraulic/accumulator.hpp"
#include "components/hydraulic/chamber.hpp"
#include "components/hydraulic/check_valve.hpp"
#include "components/hydraulic/directional_valve22.hpp"
#include "components/hydraulic/flow_control_valve.hpp"
#include "components/hydraulic/flow_source.hpp"
#include "components/hydraulic/laminar_restriction.hpp"
#include "components/hydraulic/orifice.hpp"
#include "components/hydraulic/piston.hpp"
#include "components/hydraulic/pressure_source.hpp"
#include "components/hydraulic/pump.hpp"
#include "components/hydraulic/relief_valve.hpp"
#include "components/hydraulic/relief_valve_dynamic.hpp"
#include "components/hydraulic/servo_valve.hpp"
#include "components/hydraulic/tank.hpp"
#include "components/hydraulic/volume.hpp"

namespace hydromech::testing {

SampleMap HydraulicSamples() {
  using hydraulic::Accumulator;
  using hydraulic::Chamber;
  using hydraulic::CheckValve;
  using hydraulic::DirectionalValve22;
  using hydraulic::FlowControlValve;
  using hydraulic::LaminarRestriction;
  using hydraulic::Orifice;
  using hydraulic::Piston;
  using hydraulic::Pump;
  using hydraulic::ReliefValve;
  using hydraulic::ReliefValveDynamic;
  using hydraulic::ServoValve;
  using RVD = ReliefValveDynamic;
  using DV22 = DirectionalValve22;
  using FCV = FlowControlValve;
  // The dynamic relief valve's common parameters.
  const auto rvd = [] {
    return Sample()
        .Set(RVD::kDs, 8e-3)
        .Set(RVD::kPCrack, 100e5)
        .Set(RVD::kK, 5e4)
        .Set(RVD::kM, 0.02)
        .Set(RVD::kXMax, 1e-3)
        .Range(RVD::kA, 0.0, 200.0)
        .Range(RVD::kB, 0.0, 5.0)
        .Range(RVD::kSet, 90e5, 110e5);
  };
  return {
      Samples<hydraulic::PressureSource>({Sample().Set(hydraulic::PressureSource::kP, 1e6)}),
      Samples<hydraulic::Tank>({Sample().Set(hydraulic::Tank::kP, 1e5)}),
      Samples<hydraulic::Volume>({Sample().Set(hydraulic::Volume::kV, 1e-3)}),
      Samples<LaminarRestriction>({Sample().Set(LaminarRestriction::kG, 1e-11),
                                   Sample().Set(LaminarRestriction::kL, 2.0).Set(LaminarRestriction::kD, 0.01)}),
      Samples<hydraulic::FlowSource>({Sample().Set(hydraulic::FlowSource::kQ, 1e-4)}),
      Samples<Orifice>({Sample().Set(Orifice::kD, 1e-3),
                        Sample().Set(Orifice::kAreaParam, 1e-6).Set(Orifice::kCd, 0.7).Set(Orifice::kDelta, 0.2)}),
      Samples<Accumulator>({
          Sample().Set(Accumulator::kV0, 1e-3).Set(Accumulator::kPPre, 50e5).Range(Accumulator::kV, -0.01, 0.97),
          Sample()
              .Set(Accumulator::kV0, 1e-3)
              .Set(Accumulator::kPPre, 50e5)
              .Set(Accumulator::kGIn, 1e-9)
              .Set(Accumulator::kTauTh, 1.0)
              .Range(Accumulator::kV, -0.01, 0.9)
              .Range(Accumulator::kPhi, 0.5, 1.5),
          Sample()
              .Set(Accumulator::kV0, 4e-3)
              .Set(Accumulator::kPPre, 90e5)
              .Set(Accumulator::kN, 1.0)
              .Set(Accumulator::kVDead, 1e-3)
              .Set(Accumulator::kKs, 1e13)
              .Range(Accumulator::kV, -0.5, 3.2),
          // Exact stops (events): V_L on both sides of the empty (0) and full (V_C) stops.
          Sample()
              .Set(Accumulator::kV0, 1e-3)
              .Set(Accumulator::kPPre, 50e5)
              .Set(Accumulator::kStopWidth, 0.0)
              .Range(Accumulator::kV, -0.2, 1.2),
          Sample()
              .Set(Accumulator::kV0, 1e-3)
              .Set(Accumulator::kPPre, 50e5)
              .Set(Accumulator::kStopWidth, 0.0)
              .Set(Accumulator::kGIn, 1e-9)
              .Set(Accumulator::kTauTh, 1.0)
              .Range(Accumulator::kV, -0.2, 1.2)
              .Range(Accumulator::kPhi, 0.5, 1.5),
          // Wide C1 stops (stop_width 0.1 of V_C): random V_L lands inside the smoothing.
          Sample()
              .Set(Accumulator::kV0, 1e-3)
              .Set(Accumulator::kPPre, 50e5)
              .Set(Accumulator::kStopWidth, 0.1)
              .Range(Accumulator::kV, -0.15, 1.1),
      }),
      Samples<ReliefValve>({
          Sample()
              .Set(ReliefValve::kPCrack, 100e5)
              .Set(ReliefValve::kQNom, 6.67e-4)
              .Range(ReliefValve::kA, 0.0, 300.0)
              .Range(ReliefValve::kB, 0.0, 5.0)
              .Range(ReliefValve::kSet, 90e5, 110e5),
          Sample()
              .Set(ReliefValve::kPCrack, 60e5)
              .Set(ReliefValve::kPFull, 66e5)
              .Set(ReliefValve::kAMax, 1e-5)
              .Set(ReliefValve::kControl, "gauge")
              .Range(ReliefValve::kA, 0.0, 100.0)
              .Range(ReliefValve::kB, 0.0, 5.0)
              .Range(ReliefValve::kSet, 50e5, 70e5),
          Sample()
              .Set(ReliefValve::kPCrack, 100e5)
              .Set(ReliefValve::kQNom, 6.67e-4)
              .Set(ReliefValve::kF, 0.0)
              .Range(ReliefValve::kA, 90.0, 115.0)
              .Range(ReliefValve::kB, 0.0, 5.0)
              .Range(ReliefValve::kSet, 95e5, 105e5),
          Sample()
              .Set(ReliefValve::kPCrack, 100e5)
              .Set(ReliefValve::kQNom, 6.67e-4)
              .Set(ReliefValve::kF, 0.5)
              .Range(ReliefValve::kA, 95.0, 110.0)
              .Range(ReliefValve::kB, 0.0, 2.0)
              .Range(ReliefValve::kSet, 99e5, 101e5),
      }),
      Samples<ReliefValveDynamic>({
          rvd().Set(RVD::kKff, 0.4).Range(RVD::kX, -0.1, 1.2),
          rvd().Set(RVD::kAlpha, 0.5).Set(RVD::kDamping, 20.0).Range(RVD::kX, -0.1, 1.2),
          rvd().Set(RVD::kStopWidth, 0.0).Range(RVD::kX, -0.3, 1.3),
          rvd().Set(RVD::kStopWidth, 0.1).Range(RVD::kX, -0.1, 1.1),
      }),
      Samples<CheckValve>({
          Sample().Set(CheckValve::kD, 5e-3).Range(CheckValve::kA, -5.0, 5.0).Range(CheckValve::kB, -5.0, 5.0),
          Sample()
              .Set(CheckValve::kD, 5e-3)
              .Set(CheckValve::kF, 0.0)
              .Range(CheckValve::kA, -1.0, 3.0)
              .Range(CheckValve::kB, 0.0, 1.0),
          // Wide smoothing (f = 0.5): the quadratic blends cover half of the opening range.
          Sample()
              .Set(CheckValve::kD, 5e-3)
              .Set(CheckValve::kF, 0.5)
              .Range(CheckValve::kA, 0.3, 2.0)
              .Range(CheckValve::kB, 0.0, 0.2),
      }),
      Samples<DirectionalValve22>({
          Sample()
              .Set(DV22::kQNom, 6.67e-4)
              .Range(DV22::kA, 0.0, 200.0)
              .Range(DV22::kB, 0.0, 5.0)
              .Range(DV22::kCmd, 0.0, 1.0)
              .Range(DV22::kS, -0.1, 1.1),
          Sample()
              .Set(DV22::kAMax, 1e-5)
              .Set(DV22::kOverlap, 0.2)
              .Set(DV22::kNormally, "open")
              .Set(DV22::kActuator, "ramp")
              .Range(DV22::kA, 0.0, 200.0)
              .Range(DV22::kB, 0.0, 5.0)
              .Range(DV22::kCmd, 0.0, 1.0)
              .Range(DV22::kS, -0.1, 1.1),
          Sample()
              .Set(DV22::kQNom, 6.67e-4)
              .Set(DV22::kF, 0.0)
              .Range(DV22::kA, 0.0, 200.0)
              .Range(DV22::kB, 0.0, 5.0)
              .Range(DV22::kCmd, 0.0, 1.0)
              .Range(DV22::kS, -0.2, 1.2),
          Sample()
              .Set(DV22::kAMax, 1e-5)
              .Set(DV22::kOverlap, 0.2)
              .Set(DV22::kF, 0.0)
              .Set(DV22::kNormally, "open")
              .Set(DV22::kActuator, "ramp")
              .Range(DV22::kA, 0.0, 200.0)
              .Range(DV22::kB, 0.0, 5.0)
              .Range(DV22::kCmd, 0.0, 1.0)
              .Range(DV22::kS, -0.2, 1.2),
      }),
      Samples<FlowControlValve>({
          Sample()
              .Set(FCV::kQSet, 1.67e-4)
              .Set(FCV::kACMax, 0.1)
              .Range(FCV::kA, 0.0, 200.0)
              .Range(FCV::kB, 0.0, 5.0)
              .Range(FCV::kArea, 0.02, 0.05)
              .Range(FCV::kDpM, -10.0, 20.0),
          Sample()
              .Set(FCV::kAO, 5e-6)
              .Set(FCV::kACMax, 0.1)
              .Set(FCV::kDpSet, 3e5)
              .Range(FCV::kA, 50.0, 200.0)
              .Range(FCV::kB, 0.0, 5.0)
              .Range(FCV::kArea, 0.02, 0.05)
              .Range(FCV::kDpM, 0.0, 20.0),
          // The C1 clamp (f > 0) with the metering drop across the regulation range.
          Sample()
              .Set(FCV::kAO, 5e-6)
              .Set(FCV::kACMax, 0.1)
              .Set(FCV::kDpSet, 3e5)
              .Set(FCV::kF, 0.5)
              .Range(FCV::kA, 50.0, 200.0)
              .Range(FCV::kB, 0.0, 5.0)
              .Range(FCV::kArea, 0.02, 0.05)
              .Range(FCV::kDpM, 2.8, 3.8),
      }),
      Samples<Pump>({
          Sample()
              .Set(Pump::kQMax, 6.67e-4)
              .Set(Pump::kPSet, 150e5)
              .Range(Pump::kP, 0.0, 200.0)
              .Range(Pump::kT, 0.0, 2.0)
              .Range(Pump::kSpeed, 0.0, 1.0)
              .Range(Pump::kEps, 0.0, 1.0),
          Sample()
              .Set(Pump::kQMax, 6.67e-4)
              .Set(Pump::kPSet, 150e5)
              .Set(Pump::kTau, 0.05)
              .Set(Pump::kGLeak, 1e-12)
              .Range(Pump::kP, 130.0, 160.0)
              .Range(Pump::kT, 0.0, 2.0)
              .Range(Pump::kSpeed, 0.0, 1.0)
              .Range(Pump::kEps, 0.0, 1.0),
          Sample()
              .Set(Pump::kQMax, 6.67e-4)
              .Set(Pump::kPSet, 150e5)
              .Set(Pump::kTau, 0.05)
              .Set(Pump::kF, 0.0)
              .Range(Pump::kP, 140.0, 155.0)
              .Range(Pump::kT, 0.0, 2.0)
              .Range(Pump::kSpeed, 0.0, 1.0)
              .Range(Pump::kEps, 0.0, 1.0),
          Sample()
              .Set(Pump::kQMax, 6.67e-4)
              .Set(Pump::kPSet, 150e5)
              .Set(Pump::kF, 0.5)
              .Range(Pump::kP, 143.0, 152.0)
              .Range(Pump::kT, 0.0, 1.0)
              .Range(Pump::kSpeed, 0.0, 1.0)
              .Range(Pump::kEps, 0.0, 1.0),
      }),
      Samples<Piston>({Sample().Set(Piston::kArea, 74.6e-4).Set(Piston::kDirection, -1.0)}),
      Samples<Chamber>({
          Sample().Set(Chamber::kArea, 74.6e-4).Set(Chamber::kDirection, -1.0).Set(Chamber::kVDead, 1e-5),
          Sample().Set(Chamber::kArea, 74.6e-4).Set(Chamber::kVDead, 0.0),
      }),
      Samples<ServoValve>(
          {Sample()
               .Set(ServoValve::kW, 14.3e-6)
               .Set(ServoValve::kX0, 0.0165)
               .Set(ServoValve::kPAx0, 0.82)
               .Set(ServoValve::kW0, 160.0)
               .Set(ServoValve::kZeta, 0.6)
               .Set(ServoValve::kU0, -0.02),
           Sample()  // the rating parameterisation (4.2-4.8)
               .Set(ServoValve::kQRated, 40.0 / 60000.0)
               .Set(ServoValve::kIRated, 0.3)
               .Set(ServoValve::kILin, 0.249)
               .Set(ServoValve::kQS0, 1.0 / 60000.0)
               .Set(ServoValve::kDpQS0, 210e5)
               .Set(ServoValve::kK, 0.5)
               .Set(ServoValve::kW0, 100.0)
               .Set(ServoValve::kZeta, 0.7)
               .Set(ServoValve::kCd, 0.611)
               .Set(ServoValve::kDelta, 0.137),
           Sample()  // the C1 blend instead of the event, sampled inside it
               .Set(ServoValve::kW, 14.3e-6)
               .Set(ServoValve::kX0, 0.0165)
               .Set(ServoValve::kPAx0, 0.82)
               .Set(ServoValve::kW0, 160.0)
               .Set(ServoValve::kZeta, 0.6)
               .Set(ServoValve::kXSmooth, 0.005)
               .Range(ServoValve::kSpool, -0.1, 0.1)}),
  };
}

}  // namespace hydromech::testing
