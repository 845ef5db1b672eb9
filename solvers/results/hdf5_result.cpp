#include "solvers/results/hdf5_result.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/variable_names.hpp"

namespace hydromech::solvers {

namespace {

/// An HDF5 identifier closed at the end of its scope; a failed call (id < 0) throws.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void Check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

/// Variable-length UTF-8 text: one (scalar) or a list (1-D, possibly empty).
void TextAttribute(hid_t object, const char* name, const std::vector<std::string>& values, bool scalar) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy a string type");
  Check(H5Tset_size(type, H5T_VARIABLE), "size a string type");
  Check(H5Tset_cset(type, H5T_CSET_UTF8), "set UTF-8");
  const hsize_t n = values.size();
  const Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose,
                     std::string("make the space of attribute ") + name);
  const Handle attr(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    std::string("create attribute ") + name);
  std::vector<const char*> ptrs;
  for (const std::string& v : values) ptrs.push_back(v.c_str());
  if (!ptrs.empty()) Check(H5Awrite(attr, type, ptrs.data()), std::string("write attribute ") + name);
}

void TextAttribute(hid_t object, const char* name, const std::string& value) {
  TextAttribute(object, name, {value}, true);
}

void NumberAttribute(hid_t object, const StatField& field) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar space");
  const hid_t file_type = field.count ? H5T_STD_I64LE : H5T_IEEE_F64LE;
  const Handle attr(H5Acreate2(object, field.name, file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    std::string("create attribute ") + field.name);
  const auto count = static_cast<long long>(field.value);
  Check(field.count ? H5Awrite(attr, H5T_NATIVE_LLONG, &count) : H5Awrite(attr, H5T_NATIVE_DOUBLE, &field.value),
        std::string("write attribute ") + field.name);
}

void WriteColumn(hid_t group, const std::string& dataset, const std::vector<double>& values,
                 const std::string& name, const std::string& unit, const std::string& description) {
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make the space of " + dataset);
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "make a dataset property list");
  if (n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, 16384);
    Check(H5Pset_chunk(dcpl, 1, &chunk), "chunk " + dataset);
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) Check(H5Pset_deflate(dcpl, 4), "compress " + dataset);
  }
  const Handle set(H5Dcreate2(group, dataset.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                   H5Dclose, "create dataset " + dataset);
  if (n > 0) Check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + dataset);
  TextAttribute(set, "name", name);
  TextAttribute(set, "unit", unit);
  TextAttribute(set, "description", description);
}

void WriteMeta(hid_t group, const MetadataFields& fields) {
  const Handle meta(H5Gcreate2(group, "meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group meta");
  for (const auto& [name, text] : fields.texts) TextAttribute(meta, name, text);
  for (const auto& [name, list] : fields.lists) TextAttribute(meta, name, list, false);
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
