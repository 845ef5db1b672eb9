#include "core/errors.hpp"
#include "solvers/cli/commands.hpp"

namespace hydromech::cli {

int Linearize(const std::vector<std::string>&) { throw core::InputError("linearize: not available in this build yet"); }
int FrequencyResponse(const std::vector<std::string>&) {
  throw core::InputError("freqresp: not available in this build yet");
}

}  // namespace hydromech::cli
