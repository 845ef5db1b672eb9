#include "netlists/result_columns.hpp"

#include <algorithm>
#include <sstream>

#include "core/errors.hpp"
#include "core/units.hpp"

namespace hydromech::netlists {

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

ResultColumns SelectColumns(const LoadedNetlist& net, const std::string& selection) {
  ResultColumns c;
  if (selection.empty()) {
    for (size_t i = 0; i < net.outputs.size(); ++i) c.Add(net.outputs[i], net.probes[i]);
    return c;
  }
  for (const std::string& item : SplitList(selection)) {
    const size_t colon = item.rfind(':');
    const std::string want = item.substr(0, colon);
    const std::string unit = colon == std::string::npos ? "" : item.substr(colon + 1);
    const auto alias = std::find_if(net.outputs.begin(), net.outputs.end(), [&](const auto& o) { return o.name == want; });
    try {
      if (alias != net.outputs.end()) {
        const core::Network::Probe& probe = net.probes[static_cast<size_t>(alias - net.outputs.begin())];
        OutputSpec spec = *alias;
        if (!unit.empty()) {  // from the netlist's display unit back to SI, then to this one
          const std::string si = net.network->ProbeUnit(probe);
          if (!alias->unit.empty()) spec.scale *= core::DisplayScale(alias->unit, si);  // "": a signal, as it is
          spec.unit = unit;
          ApplyDisplayUnit(spec, si, "--output " + item);
        }
        c.Add(spec, probe);
        continue;
      }
      OutputSpec spec{want, want, 1.0, unit};
      const core::Network::Probe probe = FindOutputProbe(*net.network, want);
      ApplyDisplayUnit(spec, net.network->ProbeUnit(probe), "--output " + item);
      c.Add(spec, probe);
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--output: ") + e.what());
    }
  }
  return c;
}

}  // namespace hydromech::netlists
