#pragma once
// Output files that appear only when complete: written to a temporary name beside the
// target and renamed on Commit(); removed if never committed (an earlier file at the target
// stays untouched).
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "solvers/metrics.hpp"  // Series

namespace hydromech::solvers {

/// The temporary name beside `path` ("path.tmp.<pid>") for a writer that opens files itself
/// (HDF5, MAT); Commit renames it to `path`, the destructor removes it unless committed.
class PendingPath {
 public:
  explicit PendingPath(std::string path);
  ~PendingPath();
  PendingPath(const PendingPath&) = delete;
  PendingPath& operator=(const PendingPath&) = delete;

  const std::string& path() const { return path_; }
  const std::string& tmp() const { return tmp_; }
  void Commit();  // rename; throws std::runtime_error on failure

 private:
  std::string path_, tmp_;
  bool committed_ = false;
};

/// A FILE* at a PendingPath.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() const { return file_; }
  void Commit();  // flush, close, rename; throws std::runtime_error on I/O failure
  const std::string& path() const { return pending_.path(); }

 private:
  PendingPath pending_;
  std::FILE* file_ = nullptr;
};

/// Reads a result CSV as hydromech writes it (a header "time [s],name [unit],...", then
/// numbers) into times, named columns and their units; a header cell without "[unit]" has no
/// unit. Throws core::InputError naming the file and line.
Series ReadCsv(const std::string& path);
/// ("p_brake", "Pa") -> "p_brake [Pa]"; ("u", "") -> "u": a result's header cell.
std::string HeaderCell(const std::string& name, const std::string& unit);
/// The result CSV's lines: "time [s],name [unit],...\n" and "t,v0,v1,...\n" (time to 10
/// significant digits, values to 12).
std::string CsvHeader(const std::vector<std::string>& names, const std::vector<std::string>& units);
std::string CsvRow(double t, const double* values, size_t count);
/// "p_brake [Pa]" -> ("p_brake", "Pa"); "u" -> ("u", "").
std::pair<std::string, std::string> SplitHeaderCell(const std::string& cell);

/// JSON text of a string (escaped) and of a number (null when not finite).
std::string JsonString(const std::string& s);
std::string JsonNumber(double v);

}  // namespace hydromech::solvers
