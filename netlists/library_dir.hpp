#pragma once
// Where the subcircuit library (netlists/library) is, for a program that may run from its
// build tree, from an out-of-source build or from an installed prefix (docs/python.md,
// "Install").
#include <filesystem>
#include <string>

namespace hydromech::netlists {

/// The first of: $HYDROMECH_LIBRARY (a core::InputError naming the variable when it is set
/// and not a folder); `program_dir / installed`, the installed layout relative to the
/// program (bin/ -> ../share/hydromech/netlists/library); the netlists/library of the
/// source tree the program was built from. "" when none is a folder.
std::string FindLibraryDir(const std::filesystem::path& program_dir, const std::filesystem::path& installed);

}  // namespace hydromech::netlists
