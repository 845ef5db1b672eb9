#include "components/hydraulic/line_ends.hpp"

#include <cmath>
#include <cstdio>

namespace hydromech::hydraulic::line {

namespace {
std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

void CheckLineEnd(const EndDescription& end, const core::Termination& t, std::string& error, std::string& warning) {
  const std::string who = end.component->declaration().type + " '" + end.component->name() + "' port " + end.port +
                          " (form " + end.form + ")";
  const bool flow_imposed = !t.across_imposed && t.capacitance == 0.0 && t.conductance == 0.0;
  const bool pressure_imposed = t.across_imposed || t.capacitance > 0.0;
  if (t.index_problem) {
    if (end.kind == EndKind::kFlowOutput && flow_imposed) {
      error = who + " is a pressure-input end whose flow is an output without feedthrough, and its node " +
              (t.blocked ? std::string("is blocked (nothing else connected)")
                         : std::string("imposes the flow as well (a flow source, or another flow-output port)")) +
              ": the DAE would be index 2. Fix: put a hydraulic.Volume at this node, or choose form " +
              end.other_forms + " so that port " + end.port + " is a flow-input end";
      return;
    }
    if ((end.kind == EndKind::kPressureStiff || end.kind == EndKind::kCapacitive) && pressure_imposed) {
      error = who + (end.kind == EndKind::kCapacitive ? " is a capacitive end (a volume at the port)"
                                                      : " imposes the pressure without feedthrough") +
              ", and its node " +
              (t.across_imposed ? std::string("has its pressure imposed (a pressure source)")
                                : std::string("has a volume")) +
              ": the DAE would be index 2. Fix: choose form " + end.other_forms + " so that port " + end.port +
              " is a pressure-input end" +
              (end.kind == EndKind::kPressureStiff ? std::string(", give the line friction (a series resistance)")
                                                   : std::string()) +
              ", or put a restriction between";
      return;
    }
  }
  // 1.8.2: the modes are those of the form's ideal terminations.
  const double y_t = t.across_imposed ? INFINITY : t.conductance + end.w1 * t.capacitance;  // |Y_T| at mode 1
  const double ratio = y_t * end.Z0;  // Z0 / |Z_T|
  if (end.pressure_input && !t.across_imposed && ratio < 1.0 / 3.0) {
    warning = who + " is a pressure-input end, but its termination looks high-impedance (|Z_T| ~ " +
              (ratio > 0.0 ? Format(1.0 / ratio) : std::string("inf")) +
              " Z0 at the first mode): the modes converge slowly there (docs/transmission-lines.md). A flow-input end (form " +
              end.other_forms + ") suits a closed end, a flow source or a small orifice";
  } else if (!end.pressure_input && ratio > 3.0) {
    warning = who + " is a flow-input end, but its termination looks low-impedance (" +
              (t.across_imposed ? std::string("a pressure source")
                                : "|Z_T| ~ " + Format(1.0 / ratio) + " Z0 at the first mode") +
              "): the modes converge slowly there (docs/transmission-lines.md). A pressure-input end (form " + end.other_forms +
              ") suits a volume, an accumulator, a pressure source or a large orifice";
  }
}

}  // namespace hydromech::hydraulic::line
