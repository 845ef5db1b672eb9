// Result files (solvers/results, docs/results.md): the CLI's -o run.csv / run.h5 / run.mat
// give the same values; the HDF5 file is read back by h5py (tests/solvers/read_h5_result.py),
// the MAT files (v5 and v7.3) by matio; a failed run leaves no file and keeps an earlier one.
#include <gtest/gtest.h>
#include <matio.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/result_writer.hpp"
#include "solvers/results/variable_names.hpp"
#include "test_support.hpp"

namespace hydromech {
namespace {

using solvers::VariableNames;

TEST(ResultNames, MatlabIdentifiersFromOutputNames) {
  EXPECT_EQ(VariableNames({"stand.lining.F", "der(vol.a.p)", "p_brake", "2nd", "_x_", "a..b", ""}),
            (std::vector<std::string>{"stand_lining_F", "der_vol_a_p", "p_brake", "x_2nd", "x", "a_b", "x_2"}));
  // Collisions in column order; "time", "meta" and MATLAB keywords are taken.
  EXPECT_EQ(VariableNames({"a.b", "a_b", "a(b)", "time", "meta", "end", "time_2"}),
            (std::vector<std::string>{"a_b", "a_b_2", "a_b_3", "time_2", "meta_2", "end_2", "time_2_2"}));
  const std::string long_name(70, 'q');
  const std::vector<std::string> two = VariableNames({long_name, long_name});
  EXPECT_EQ(two[0], std::string(63, 'q'));
  EXPECT_EQ(two[1], std::string(61, 'q') + "_2");
}

TEST(ResultNames, FormatFromTheExtension) {
  using solvers::ResultFormat;
  EXPECT_EQ(solvers::ResultFormatOf("out/run.csv", "-o"), ResultFormat::kCsv);
  EXPECT_EQ(solvers::ResultFormatOf("run", "-o"), ResultFormat::kCsv);
  EXPECT_EQ(solvers::ResultFormatOf("run.H5", "-o"), ResultFormat::kHdf5);
  EXPECT_EQ(solvers::ResultFormatOf("run.hdf5", "-o"), ResultFormat::kHdf5);
  EXPECT_EQ(solvers::ResultFormatOf("a.b/run.mat", "-o"), ResultFormat::kMat);
  EXPECT_THROW(solvers::ResultFormatOf("run.xlsx", "-o"), core::InputError);
  EXPECT_EQ(solvers::ParseMatVersion("7.3", "--mat-version"), solvers::MatVersion::kV73);
  EXPECT_THROW(solvers::ParseMatVersion("7", "--mat-version"), core::InputError);
}

// Dotted probe names, a derivative, an alias in a display unit and a signal without unit.
const char* kNetlist = R"json(// charged through a restriction from a sine-driven source
{
  "name": "writers",
  "description": "sine source -> restriction -> volume",
  "parameters": {"P": "10 bar"},
  "components": {"src": {"type": "hydraulic.PressureSource"},
                 "sig": {"type": "signal.Sine", "params": {"amplitude": "2 bar", "offset": "P", "frequency": "5 Hz"}},
                 "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-10}},
                 "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L", "p0": 0}}},
  "connections": [["src.a", "r.a"], ["r.b", "vol.a"], ["sig.y", "src.p_in"]],
  "simulation": {"t_end": 0.4, "output_interval": 0.01, "init": "given"},
  "outputs": ["vol.a.p", "der(vol.a.p)", {"name": "q_in", "var": "r.a.q", "unit": "L/min"}, "sig.y"]
}
)json";
const std::vector<std::string> kNames = {"vol.a.p", "der(vol.a.p)", "q_in", "sig.y"};
const std::vector<std::string> kVariables = {"vol_a_p", "der_vol_a_p", "q_in", "sig_y"};
const std::vector<std::string> kUnits = {"Pa", "Pa/s", "L/min", ""};
const std::vector<std::string> kDescriptions = {"vol.a.p", "der(vol.a.p)", "r.a.q", "sig.y"};

/// A directory with the netlist and its CSV result (the reference the other formats must equal).
class ResultFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("w.json", kNetlist);
    const testing::CliResult r = Run("-o run.csv");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    csv_ = solvers::ReadCsv(dir_.path() + "/run.csv");
    ASSERT_EQ(csv_.names, kNames);
    ASSERT_EQ(csv_.units, kUnits);
    ASSERT_GT(csv_.t.size(), 30u);
  }
  testing::CliResult Run(const std::string& args) const {
    return testing::RunCli("run w.json --quiet --set P=12bar --set sig.frequency=4Hz " + args, dir_.path());
  }
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }

  testing::TempDir dir_;
  solvers::Series csv_;
};

/// The CSV's 12 significant digits (10 for time).
void ExpectNear(const std::vector<double>& got, const std::vector<double>& csv, double rtol, const std::string& what) {
  ASSERT_EQ(got.size(), csv.size()) << what;
  for (size_t i = 0; i < csv.size(); ++i) {
    ASSERT_NEAR(got[i], csv[i], rtol * std::abs(csv[i]) + 1e-300) << what << " row " << i;
  }
}

TEST_F(ResultFiles, Hdf5ReadBackByH5pyEqualsTheCsv) {
  const testing::CliResult r = Run("-o run.h5");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string cmd = std::string("'") + HYDROMECH_TEST_PYTHON + "' '" + HYDROMECH_SOURCE_DIR +
                          "/tests/solvers/read_h5_result.py' run.h5 run.csv w.json P=12bar sig.frequency=4Hz";
  const testing::CliResult py = testing::RunCommand(cmd, dir_.path());
  EXPECT_EQ(py.exit_code, 0) << py.out;
  EXPECT_NE(py.out.find("h5 result ok: 4 columns"), std::string::npos) << py.out;
}

/// A MAT file read back with matio.
class MatFile {
 public:
  explicit MatFile(const std::string& path) : mat_(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {}
  ~MatFile() {
    for (matvar_t* v : read_) Mat_VarFree(v);
    if (mat_) Mat_Close(mat_);
  }
  bool ok() const { return mat_ != nullptr; }
  mat_ft version() const { return Mat_GetVersion(mat_); }
  matvar_t* Var(const std::string& name) {
    matvar_t* v = Mat_VarRead(mat_, name.c_str());
    if (v) read_.push_back(v);
    return v;
  }
  /// An n x 1 double column.
  std::vector<double> Column(const std::string& name) {
    const matvar_t* v = Var(name);
    if (v == nullptr || v->class_type != MAT_C_DOUBLE || v->rank != 2 || v->dims[1] != 1) return {};
    const auto* d = static_cast<const double*>(v->data);
    return std::vector<double>(d, d + v->dims[0]);
  }

 private:
  mat_t* mat_;
  std::vector<matvar_t*> read_;
};

/// A char array's text (UTF-16 as written, or bytes).
std::string Text(const matvar_t* v) {
  if (v == nullptr || v->class_type != MAT_C_CHAR) return "<not char>";
  std::string s;
  const size_t n = v->rank == 2 ? v->dims[0] * v->dims[1] : 0;
  for (size_t i = 0; i < n; ++i) {
    s += v->data_type == MAT_T_UINT16 ? static_cast<char>(static_cast<const uint16_t*>(v->data)[i])
                                      : static_cast<const char*>(v->data)[i];
  }
  return s;
}

std::string Field(matvar_t* s, const char* name) { return Text(Mat_VarGetStructFieldByName(s, name, 0)); }

std::vector<std::string> Cell(matvar_t* s, const char* name) {
  matvar_t* cell = Mat_VarGetStructFieldByName(s, name, 0);
  if (cell == nullptr || cell->class_type != MAT_C_CELL) return {"<not a cell>"};
  std::vector<std::string> out;
  for (size_t i = 0; i < cell->dims[0] * cell->dims[1]; ++i) out.push_back(Text(Mat_VarGetCell(cell, static_cast<int>(i))));
  return out;
}

double Number(matvar_t* s, const char* name) {
  const matvar_t* v = Mat_VarGetStructFieldByName(s, name, 0);
  return v && v->class_type == MAT_C_DOUBLE ? *static_cast<const double*>(v->data) : NAN;
}

void ExpectMatEqualsCsv(const std::string& path, mat_ft version, const solvers::Series& csv) {
  MatFile mat(path);
  ASSERT_TRUE(mat.ok()) << path;
  EXPECT_EQ(mat.version(), version);
  ExpectNear(mat.Column("time"), csv.t, 1e-9, "time");
  for (size_t k = 0; k < kVariables.size(); ++k) ExpectNear(mat.Column(kVariables[k]), csv.columns[k], 1e-11, kVariables[k]);
  matvar_t* meta = mat.Var("meta");
  ASSERT_NE(meta, nullptr);
  ASSERT_EQ(meta->class_type, MAT_C_STRUCT);
  EXPECT_EQ(Cell(meta, "variables"), kVariables);
  EXPECT_EQ(Cell(meta, "names"), kNames);
  EXPECT_EQ(Cell(meta, "units"), kUnits);
  EXPECT_EQ(Cell(meta, "descriptions"), kDescriptions);
  EXPECT_EQ(Cell(meta, "overrides"), (std::vector<std::string>{"P=12bar", "sig.frequency=4Hz"}));
  EXPECT_EQ(Field(meta, "netlist"), "w.json");
  EXPECT_EQ(Field(meta, "netlist_text"), kNetlist);
  EXPECT_EQ(Field(meta, "name"), "writers");
  EXPECT_EQ(Field(meta, "description"), "sine source -> restriction -> volume");
  matvar_t* solver = Mat_VarGetStructFieldByName(meta, "solver", 0);
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(Number(solver, "unknowns"), 3.0);  // integrated: the source's flow is settled by the reduction
  EXPECT_GT(Number(solver, "steps"), 10.0);
  EXPECT_GT(Number(solver, "wall_seconds"), 0.0);
  EXPECT_EQ(Cell(solver, "warnings"), std::vector<std::string>{});
}

TEST_F(ResultFiles, MatV5ReadBackByMatioEqualsTheCsv) {
  const testing::CliResult r = Run("-o run.mat");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ExpectMatEqualsCsv(Path("run.mat"), MAT_FT_MAT5, csv_);
}

TEST_F(ResultFiles, MatV73ReadBackByMatioEqualsTheCsv) {
  const testing::CliResult r = Run("-o run73.mat --mat-version 7.3");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ExpectMatEqualsCsv(Path("run73.mat"), MAT_FT_MAT73, csv_);
}

std::string Contents(const std::string& path) {
  std::ostringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

// IDA fails (tolerances below double precision) after the file was opened: exit 3, the
// earlier result at the path is untouched and no temporary file is left.
TEST_F(ResultFiles, FailedRunKeepsTheEarlierFileAndLeavesNoOther) {
  for (const std::string name : {"run.csv", "old.h5", "old.mat", "old73.mat", "new.h5", "new.mat"}) {
    if (name.rfind("old", 0) == 0) dir_.Write(name, "an earlier result\n");
    const std::string extra = name.find("73") != std::string::npos ? " --mat-version 7.3" : "";
    const testing::CliResult r = Run("-o " + name + extra + " --rtol 1e-18 --atol 1e-18");
    EXPECT_EQ(r.exit_code, 3) << name << ": " << r.out;
    if (name.rfind("new", 0) == 0) {
      EXPECT_FALSE(std::filesystem::exists(Path(name))) << name;
    } else if (name.rfind("old", 0) == 0) {
      EXPECT_EQ(Contents(Path(name)), "an earlier result\n") << name;
    }
  }
  EXPECT_EQ(solvers::ReadCsv(Path("run.csv")).t, csv_.t);
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "left behind: " << entry.path();
  }
}

TEST_F(ResultFiles, UnknownExtensionAndMisplacedMatVersionAreBadInput) {
  testing::CliResult r = Run("-o run.xlsx");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("-o run.xlsx: unknown result format \".xlsx\" (expected .csv, .h5, .hdf5 or .mat)"),
            std::string::npos)
      << r.out;
  r = Run("-o run.h5 --mat-version 7.3");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--mat-version: only for a .mat result"), std::string::npos) << r.out;
  r = Run("-o run.mat --mat-version 6");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--mat-version: expected 5 or 7.3, got \"6\""), std::string::npos) << r.out;
  for (const char* name : {"run.xlsx", "run.h5", "run.mat"}) EXPECT_FALSE(std::filesystem::exists(Path(name))) << name;
}

}  // namespace
}  // namespace hydromech
