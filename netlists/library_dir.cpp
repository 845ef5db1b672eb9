#include "netlists/library_dir.hpp"

#include <cstdlib>

#include "core/errors.hpp"

#ifndef HYDROMECH_SOURCE_LIBRARY
#define HYDROMECH_SOURCE_LIBRARY ""
#endif

namespace hydromech::netlists {

std::string FindLibraryDir(const std::filesystem::path& program_dir, const std::filesystem::path& installed) {
  std::error_code ec;
  const char* env = std::getenv("HYDROMECH_LIBRARY");
  if (env != nullptr && *env != '\0') {
    if (!std::filesystem::is_directory(env, ec)) {
      throw core::InputError(std::string("HYDROMECH_LIBRARY=") + env + ": not a folder (the subcircuit library)");
    }
    return env;
  }
  if (!program_dir.empty() && !installed.empty()) {
    const std::filesystem::path dir = (program_dir / installed).lexically_normal();
    if (std::filesystem::is_directory(dir, ec)) return dir.string();
  }
  const std::filesystem::path source = HYDROMECH_SOURCE_LIBRARY;
  return !source.empty() && std::filesystem::is_directory(source, ec) ? source.string() : "";
}

}  // namespace hydromech::netlists
