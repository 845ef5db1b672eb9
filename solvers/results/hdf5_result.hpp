#pragma once
// HDF5 results (libhdf5, docs/results.md "HDF5"). WriteHdf5Run lays one run out in a group:
// the file's root for `hydromech run -o run.h5`, a /runs/<id> group for a sweep.
#include <hdf5.h>

#include <memory>
#include <string>
#include <vector>

#include "solvers/results/result_writer.hpp"

namespace hydromech::solvers {

/// Writes into `group`:
///   time          float64 [n], attributes name "time", unit "s", description
///   <variable>    float64 [n] per column, named by VariableNames (stand.lining.F ->
///                 stand_lining_F); attributes name (the column's own name), unit, description
///   meta/         attributes: the texts and lists of LayOutMetadata (variables, names, units
///                 give the column order)
///   meta/solver/  attributes: the solver statistics (int64 counts, float64 wall_seconds),
///                 warnings, settled
/// Datasets are chunked and deflate-compressed when the filter is there. `descriptions` may
/// be empty. Throws std::runtime_error when the library fails.
void WriteHdf5Run(hid_t group, const Series& series, const std::vector<std::string>& descriptions,
                  const RunMetadata& meta);

/// While alive, the library does not print its error stack (the caller's message says what failed).
class Hdf5Quiet {
 public:
  Hdf5Quiet();
  ~Hdf5Quiet();
  Hdf5Quiet(const Hdf5Quiet&) = delete;
  Hdf5Quiet& operator=(const Hdf5Quiet&) = delete;

 private:
  H5E_auto2_t report_ = nullptr;
  void* data_ = nullptr;
};

/// A writer of WriteHdf5Run into a new file (root group). Throws core::InputError when the
/// file cannot be created.
std::unique_ptr<ResultWriter> OpenHdf5Result(const std::string& path, const std::vector<ResultColumn>& columns);

}  // namespace hydromech::solvers
