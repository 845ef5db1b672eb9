#include "solvers/results/hdf5_result.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/hdf5_support.hpp"
#include "solvers/results/variable_names.hpp"

namespace hydromech::solvers {

namespace {

using hdf5::Check;
using hdf5::Handle;
using hdf5::NumberAttribute;
using hdf5::TextAttribute;
using hdf5::WriteColumn;

void WriteMeta(hid_t group, const MetadataFields& fields) {
  const Handle meta(H5Gcreate2(group, "meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group meta");
  for (const auto& [name, text] : fields.texts) TextAttribute(meta, name, text);
  for (const auto& [name, list] : fields.lists) TextAttribute(meta, name, list, false);
  if (fields.solver.empty() && fields.solver_lists.empty()) return;
  const Handle solver(H5Gcreate2(meta, "solver", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                      "create group meta/solver");
  for (const StatField& f : fields.solver) NumberAttribute(solver, f);
  for (const auto& [name, list] : fields.solver_lists) TextAttribute(solver, name, list, false);
}

std::string At(const std::vector<std::string>& v, size_t k) { return k < v.size() ? v[k] : ""; }

class Hdf5ResultWriter : public BufferedResultWriter {
 public:
  Hdf5ResultWriter(const std::string& path, const std::vector<ResultColumn>& columns)
      : BufferedResultWriter(columns), pending_(path) {
    errno = 0;
    {
      const Hdf5Quiet quiet;
      file_ = H5Fcreate(pending_.tmp().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    }
    const int error = errno;
    if (file_ < 0) {
      throw core::InputError("cannot write " + path + ": " + (error != 0 ? std::strerror(error) : "HDF5 error"));
    }
  }
  ~Hdf5ResultWriter() override {
    if (file_ >= 0) H5Fclose(file_);
  }
  void Commit(const RunMetadata& meta) override {
    WriteHdf5Run(file_, series_, descriptions_, meta);
    const herr_t closed = H5Fclose(file_);
    file_ = -1;
    Check(closed, "close " + pending_.path());
    pending_.Commit();
  }

 private:
  PendingPath pending_;
  hid_t file_ = -1;
};

}  // namespace

Hdf5Quiet::Hdf5Quiet() {
  H5Eget_auto2(H5E_DEFAULT, &report_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Hdf5Quiet::~Hdf5Quiet() { H5Eset_auto2(H5E_DEFAULT, report_, data_); }

void WriteHdf5Run(hid_t group, const Series& series, const std::vector<std::string>& descriptions,
                  const RunMetadata& meta) {
  WriteColumn(group, "time", series.t, "time", "s", "time");
  const std::vector<std::string> variables = VariableNames(series.names);
  for (size_t k = 0; k < series.names.size(); ++k) {
    WriteColumn(group, variables[k], series.columns[k], series.names[k], At(series.units, k), At(descriptions, k));
  }
  WriteMeta(group, LayOutMetadata(series, descriptions, meta));
}

std::unique_ptr<ResultWriter> OpenHdf5Result(const std::string& path, const std::vector<ResultColumn>& columns) {
  return std::make_unique<Hdf5ResultWriter>(path, columns);
}

}  // namespace hydromech::solvers
