#pragma once
// An output file that appears only when complete: written to a temporary name
// beside the target and renamed on Commit(); removed if never committed.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "solvers/metrics.hpp"  // Series

namespace hydromech::solvers {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() const { return file_; }
  void Commit();  // flush, close, rename; throws std::runtime_error on I/O failure
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

/// Reads a result CSV as hydromech writes it (a header "time [s],name [unit],...", then
/// numbers) into times, named columns and their units; a header cell without "[unit]" has no
/// unit. Throws core::InputError naming the file and line.
Series ReadCsv(const std::string& path);
/// "p_brake [Pa]" -> ("p_brake", "Pa"); "u" -> ("u", "").
std::pair<std::string, std::string> SplitHeaderCell(const std::string& cell);

/// JSON text of a string (escaped) and of a number (null when not finite).
std::string JsonString(const std::string& s);
std::string JsonNumber(double v);

}  // namespace hydromech::solvers
