#pragma once
// Causality of a transmission line's ends (docs/transmission-lines.md, the form): which terminations make
// the DAE index 2 (an error naming the line, the port and the fix) and which
// merely contradict the chosen form (a warning, 1.8.2). Shared by
// hydraulic.ModalLine and hydraulic.LumpedLine.
#include <string>

#include "core/component.hpp"

namespace hydromech::hydraulic::line {

enum class EndKind {
  kFlowOutput,           // pressure-input end: the port flow is a function of states (no feedthrough)
  kPressureFeedthrough,  // flow-input end: the port pressure is states + a series resistance x flow
  kPressureStiff,        // flow-input end: the port pressure is a function of states (no feedthrough)
  kCapacitive,           // a capacitance at the port (a lumped chain's end node, or the residual compliance)
};

struct EndDescription {
  const core::ComponentBase* component;
  std::string form;          // "PQ" ...
  std::string port;          // "a" / "b"
  EndKind kind;
  bool pressure_input;       // the form treats this end as pressure-imposed (low-impedance termination)
  std::string other_forms;   // the forms in which this end has the other causality
  double Z0;                 // characteristic impedance
  double w1;                 // first modal angular frequency of the form's family
};

/// Implements ComponentBase::CheckTermination for one line end.
void CheckLineEnd(const EndDescription& end, const core::Termination& t, std::string& error, std::string& warning);

}  // namespace hydromech::hydraulic::line
