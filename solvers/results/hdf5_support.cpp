#include "solvers/results/hdf5_support.hpp"

#include <algorithm>
#include <stdexcept>

namespace hydromech::solvers::hdf5 {

namespace {

/// A variable-length UTF-8 string type.
hid_t TextType() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (type < 0) throw std::runtime_error("HDF5: cannot copy a string type");
  if (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
    H5Tclose(type);
    throw std::runtime_error("HDF5: cannot make a UTF-8 string type");
  }
  return type;
}

}  // namespace

Handle::Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
  if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
}

hid_t CreateGroup(hid_t parent, const std::string& name) {
  const hid_t g = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: cannot create group " + name);
  return g;
}

void Check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

/// Variable-length UTF-8 text: one (scalar) or a list (1-D, possibly empty).
void TextAttribute(hid_t object, const char* name, const std::vector<std::string>& values, bool scalar) {
  const Handle type(TextType(), H5Tclose, "make a string type");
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


void WriteIntColumn(hid_t group, const std::string& dataset, const std::vector<long long>& values) {
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make the space of " + dataset);
  const Handle set(H5Dcreate2(group, dataset.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose, "create dataset " + dataset);
  if (n > 0) Check(H5Dwrite(set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + dataset);
}

void WriteTextColumn(hid_t group, const std::string& dataset, const std::vector<std::string>& values) {
  const Handle type(TextType(), H5Tclose, "make a string type");
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make the space of " + dataset);
  const Handle set(H5Dcreate2(group, dataset.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                   "create dataset " + dataset);
  std::vector<const char*> ptrs;
  for (const std::string& v : values) ptrs.push_back(v.c_str());
  if (n > 0) Check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "write " + dataset);
}

}  // namespace hydromech::solvers::hdf5
