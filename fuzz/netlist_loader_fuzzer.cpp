// libFuzzer harness: a netlist text through netlists::LoadNetlistText, the function the
// CLI's LoadNetlistFile calls after reading the file, which also builds the core::Network.
// A few evaluations of the built network follow (start values, residual, Jacobian, modes).
//
// Input: the netlist text. Leading lines "//--set NAME=VALUE" (JSON comments, so the
// netlist parser skips them) become --set overrides through netlists::ParseOverride, as
// on the command line. Relative "extends" and subcircuit paths resolve against
// HYDROMECH_FUZZ_BASE_DIR (examples/ of the source tree), so "../netlists/..." works.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "fuzz/fuzz_support.hpp"
#include "netlists/loader.hpp"

namespace {

using namespace hydromech;

// A netlist may name any file in "extends" or "subcircuits"; reading a device or a
// procfs file ("/dev/zero", "/dev/stdin") never ends, which is not what this harness
// looks for, so such inputs are skipped (docs/fuzzing.md).
bool NamesSpecialFile(std::string_view text) {
  for (const char* p : {"/dev", "/proc", "/sys", "\\/dev", "\\/proc", "\\/sys", "\\u00"}) {
    if (text.find(p) != std::string_view::npos) return true;
  }
  return false;
}

void Exercise(const netlists::LoadedNetlist& net) {
  const core::Network& n = *net.network;
  const int size = n.size();
  std::vector<double> y(size, 0.0), yp(size, 0.0), f(size, 0.0), jac(n.nnz(), 0.0);
  n.Start(y.data(), yp.data());
  n.Residual(net.simulation.t0, y.data(), yp.data(), f.data());
  n.Jacobian(net.simulation.t0, y.data(), yp.data(), 1.0, 1.0, jac.data());
  const std::vector<double> modes = n.InitialModes(net.simulation.t0, y.data(), yp.data());
  if (static_cast<int>(modes.size()) != n.num_modes()) {
    fuzz::Finding("netlist_loader_fuzzer", "InitialModes size differs from num_modes()");
  }
  for (const core::Network::Probe& p : net.probes) (void)n.Evaluate(p, net.simulation.t0, y.data(), yp.data());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  if (NamesSpecialFile(text)) return 0;

  std::vector<netlists::Override> overrides;
  size_t pos = 0;
  static constexpr std::string_view kSet = "//--set ";
  while (text.compare(pos, kSet.size(), kSet) == 0) {
    const size_t end = text.find('\n', pos);
    const std::string arg = text.substr(pos + kSet.size(), end == std::string::npos ? std::string::npos
                                                                                      : end - pos - kSet.size());
    try {
      overrides.push_back(netlists::ParseOverride(arg));
    } catch (const core::InputError&) {
      return 0;
    }
    if (end == std::string::npos) break;
    pos = end + 1;
  }

  try {
    const netlists::LoadedNetlist net =
        netlists::LoadNetlistText(text, "fuzz.json", overrides, DefaultRegistry(), HYDROMECH_FUZZ_BASE_DIR);
    if (!net.network) fuzz::Finding("netlist_loader_fuzzer", "LoadNetlistText returned no network");
    if (net.probes.size() != net.outputs.size()) {
      fuzz::Finding("netlist_loader_fuzzer", "one probe per output expected");
    }
    Exercise(net);
  } catch (const core::InputError&) {
    // Expected: bad input, reported with its JSON path.
  } catch (const std::exception& e) {
    fuzz::Finding("netlist_loader_fuzzer", e);
  }
  return 0;
}
