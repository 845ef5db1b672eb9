#pragma once
// An output file that appears only when complete: written to a temporary name
// beside the target and renamed on Commit(); removed if never committed.
#include <cstdio>
#include <string>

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

}  // namespace hydromech::solvers
