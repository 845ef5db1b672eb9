#pragma once
// An output file that appears only when complete: written to a temporary name
// beside the target and renamed on Commit(); removed if never committed.
#include <cstdio>
#include <string>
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

/// Reads a result CSV as hydromech writes it (a header "time,name,...", then numbers)
/// into times and named columns; throws core::InputError naming the file and line.
Series ReadCsv(const std::string& path);

/// JSON text of a string (escaped) and of a number (null when not finite).
std::string JsonString(const std::string& s);
std::string JsonNumber(double v);

}  // namespace hydromech::solvers
