// The subcircuit library of `hydromech components`, found from the executable's location
// (netlists/library_dir.hpp: $HYDROMECH_LIBRARY, the installed layout, the source tree).
#include <filesystem>

#include "netlists/library_dir.hpp"
#include "solvers/cli/commands.hpp"

#ifndef HYDROMECH_BIN_TO_LIBRARY
#define HYDROMECH_BIN_TO_LIBRARY "../share/hydromech/netlists/library"
#endif

namespace hydromech::cli {

std::string LibraryDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return netlists::FindLibraryDir(ec ? std::filesystem::path() : exe.parent_path(), HYDROMECH_BIN_TO_LIBRARY);
}

}  // namespace hydromech::cli
