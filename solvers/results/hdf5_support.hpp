#pragma once
// The few libhdf5 calls the result files are made of (solvers/results/hdf5_result.cpp, the
// sweep's file solvers/sweep/sweep_files.cpp): scoped identifiers, text and number
// attributes, 1-D columns of numbers and of texts. Every failed call throws
// std::runtime_error("HDF5: cannot ...").
#include <hdf5.h>

#include <string>
#include <vector>

#include "solvers/results/result_writer.hpp"  // StatField

namespace hydromech::solvers::hdf5 {

/// An HDF5 identifier closed at the end of its scope; a failed call (id < 0) throws.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what);
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void Check(herr_t status, const std::string& what);

/// A new group `name` in `parent`.
hid_t CreateGroup(hid_t parent, const std::string& name);

/// Variable-length UTF-8 text: one (scalar) or a list (1-D, possibly empty).
void TextAttribute(hid_t object, const char* name, const std::vector<std::string>& values, bool scalar);
void TextAttribute(hid_t object, const char* name, const std::string& value);
/// A scalar: int64 for a count, else float64.
void NumberAttribute(hid_t object, const StatField& field);

/// float64 [n], chunked and deflate-compressed when the filter is there; attributes name,
/// unit, description.
void WriteColumn(hid_t group, const std::string& dataset, const std::vector<double>& values, const std::string& name,
                 const std::string& unit, const std::string& description);
/// int64 [n].
void WriteIntColumn(hid_t group, const std::string& dataset, const std::vector<long long>& values);
/// Variable-length UTF-8 strings [n].
void WriteTextColumn(hid_t group, const std::string& dataset, const std::vector<std::string>& values);

}  // namespace hydromech::solvers::hdf5
