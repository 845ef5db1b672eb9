#include "solvers/results/mat_result.hpp"

#include <iconv.h>
#include <matio.h>

#include <cstdint>
#include <stdexcept>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/hdf5_result.hpp"  // Hdf5Quiet: matio writes v7.3 through libhdf5
#include "solvers/results/variable_names.hpp"

namespace hydromech::solvers {

namespace {

using Var = std::unique_ptr<matvar_t, decltype(&Mat_VarFree)>;

Var Checked(matvar_t* v, const std::string& what) {
  if (v == nullptr) throw std::runtime_error("matio: cannot create " + what);
  return Var(v, Mat_VarFree);
}

/// UTF-8 as UTF-16 code units (bytes as Latin-1 when the text is not UTF-8).
std::vector<uint16_t> Utf16(const std::string& s) {
  std::vector<uint16_t> out(s.begin(), s.end());
  for (uint16_t& c : out) c &= 0xff;
  iconv_t cd = iconv_open("UTF-16LE", "UTF-8");
  if (cd == reinterpret_cast<iconv_t>(-1)) return out;
  std::string in = s;
  std::vector<char> buf(2 * s.size() + 2);
  char* src = in.data();
  char* dst = buf.data();
  size_t src_left = in.size(), dst_left = buf.size();
  const bool ok = iconv(cd, &src, &src_left, &dst, &dst_left) != static_cast<size_t>(-1);
  iconv_close(cd);
  if (!ok) return out;
  out.clear();
  for (const char* p = buf.data(); p + 1 < dst; p += 2) {
    out.push_back(static_cast<uint16_t>(static_cast<unsigned char>(p[0]) | static_cast<unsigned char>(p[1]) << 8));
  }
  return out;
}

/// A char row vector ('' is 0 x 0, as MATLAB writes it).
Var Text(const char* name, const std::string& s) {
  std::vector<uint16_t> units = Utf16(s);
  size_t dims[2] = {units.empty() ? 0u : 1u, units.size()};
  return Checked(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0), "text");
}

/// An n x 1 cell of char.
Var TextCell(const char* name, const std::vector<std::string>& list) {
  size_t dims[2] = {list.size(), 1};
  Var cell = Checked(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0), "cell");
  for (size_t i = 0; i < list.size(); ++i) Mat_VarSetCell(cell.get(), static_cast<int>(i), Text(nullptr, list[i]).release());
  return cell;
}

Var Column(const char* name, const std::vector<double>& values) {
  size_t dims[2] = {values.size(), 1};
  return Checked(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(values.data()), 0),
                 "a column");
}

Var Struct(const char* name) {
  size_t dims[2] = {1, 1};
  const char* none[] = {nullptr};
  return Checked(Mat_VarCreateStruct2(name, 2, dims, none), "struct");
}

void SetField(matvar_t* s, const char* field, Var value) {
  Mat_VarAddStructField(s, field);
  Mat_VarSetStructFieldByName(s, field, 0, value.release());
}

Var Meta(const MetadataFields& fields) {
  Var meta = Struct("meta");
  for (const auto& [name, text] : fields.texts) SetField(meta.get(), name, Text(nullptr, text));
  for (const auto& [name, list] : fields.lists) SetField(meta.get(), name, TextCell(nullptr, list));
  Var solver = Struct(nullptr);
  for (const StatField& f : fields.solver) SetField(solver.get(), f.name, Column(nullptr, {f.value}));
  for (const auto& [name, list] : fields.solver_lists) SetField(solver.get(), name, TextCell(nullptr, list));
  SetField(meta.get(), "solver", std::move(solver));
  return meta;
}

class MatResultWriter : public BufferedResultWriter {
 public:
  MatResultWriter(const std::string& path, const std::vector<ResultColumn>& columns, MatVersion version)
      : BufferedResultWriter(columns), pending_(path), version_(version) {
    const Hdf5Quiet quiet;
    mat_ = Mat_CreateVer(pending_.tmp().c_str(), nullptr, version == MatVersion::kV73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
    if (mat_ == nullptr) throw core::InputError("cannot write " + path);
  }
  ~MatResultWriter() override {
    if (mat_ != nullptr) Mat_Close(mat_);
  }
  void Commit(const RunMetadata& meta) override {
    Write(Column("time", series_.t));
    const std::vector<std::string> variables = VariableNames(series_.names);
    for (size_t k = 0; k < variables.size(); ++k) Write(Column(variables[k].c_str(), series_.columns[k]));
    Write(Meta(LayOutMetadata(series_, descriptions_, meta)));
    const int closed = Mat_Close(mat_);
    mat_ = nullptr;
    if (closed != 0) throw std::runtime_error("matio: cannot close " + pending_.path());
    pending_.Commit();
  }

 private:
  void Write(const Var& v) {
    const matio_compression z = version_ == MatVersion::kV73 ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
    if (Mat_VarWrite(mat_, v.get(), z) != 0) {
      throw std::runtime_error("matio: cannot write " + std::string(v->name ? v->name : "") + " to " + pending_.path());
    }
  }

  PendingPath pending_;
  MatVersion version_;
  mat_t* mat_ = nullptr;
};

}  // namespace

std::unique_ptr<ResultWriter> OpenMatResult(const std::string& path, const std::vector<ResultColumn>& columns,
                                            MatVersion version) {
  return std::make_unique<MatResultWriter>(path, columns, version);
}

}  // namespace hydromech::solvers
