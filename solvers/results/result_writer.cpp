#include "solvers/results/result_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/hdf5_result.hpp"
#include "solvers/results/mat_result.hpp"
#include "solvers/results/variable_names.hpp"

namespace hydromech::solvers {

namespace {

/// The CSV result: a header "time [s],name [unit],..." then one line per row, streamed.
class CsvResultWriter : public ResultWriter {
 public:
  CsvResultWriter(const std::string& path, const std::vector<ResultColumn>& columns)
      : file_(path), count_(columns.size()) {
    std::vector<std::string> names, units;
    for (const ResultColumn& c : columns) names.push_back(c.name), units.push_back(c.unit);
    std::fputs(CsvHeader(names, units).c_str(), file_.get());
  }
  void Row(double t, const double* values) override { std::fputs(CsvRow(t, values, count_).c_str(), file_.get()); }
  void Commit(const RunMetadata&) override { file_.Commit(); }

 private:
  AtomicFile file_;
  size_t count_;
};

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::vector<StatField> StatFields(const SolverStats& s) {
  const auto n = [](long v) { return static_cast<double>(v); };
  return {
      {"unknowns", static_cast<double>(s.unknowns), true},
      {"nonzeros", n(s.nonzeros), true},
      {"steps", n(s.steps), true},
      {"residual_evals", n(s.residual_evals), true},
      {"jacobian_evals", n(s.jacobian_evals), true},
      {"klu_factorizations", n(s.factorizations), true},
      {"nonlinear_iterations", n(s.nonlinear_iterations), true},
      {"error_test_failures", n(s.error_test_failures), true},
      {"convergence_failures", n(s.convergence_failures), true},
      {"reinitialisations", n(s.reinitialisations), true},
      {"events", n(s.events), true},
      {"recoveries", n(s.recoveries), true},
      {"releases", n(s.releases), true},
      {"low_order_dwells", n(s.low_order_dwells), true},
      {"exact_newton_inits", n(s.exact_newton_inits), true},
      {"steady_iterations", n(s.steady_iterations), true},
      {"wall_seconds", s.wall_seconds, false},
  };
}

MetadataFields LayOutMetadata(const Series& series, const std::vector<std::string>& descriptions,
                              const RunMetadata& meta) {
  MetadataFields f;
  f.texts = {{"format", "hydromech result 1"},
             {"netlist", meta.netlist},
             {"netlist_text", meta.netlist_text},
             {"name", meta.name},
             {"description", meta.description}};
  f.lists = {{"overrides", meta.overrides},
             {"variables", VariableNames(series.names)},
             {"names", series.names},
             {"units", series.units},
             {"descriptions", descriptions}};
  if (!meta.with_stats) return f;
  f.solver = StatFields(meta.stats);
  f.solver_lists = {{"warnings", meta.stats.warnings}, {"settled", meta.stats.settled}};
  return f;
}

ResultFormat ResultFormatOf(const std::string& path, const std::string& flag) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext.empty() || ext == ".csv") return ResultFormat::kCsv;
  if (ext == ".h5" || ext == ".hdf5") return ResultFormat::kHdf5;
  if (ext == ".mat") return ResultFormat::kMat;
  throw core::InputError(flag + " " + path + ": unknown result format \"" + ext +
                         "\" (expected .csv, .h5, .hdf5 or .mat)");
}

MatVersion ParseMatVersion(const std::string& text, const std::string& flag) {
  if (text == "5") return MatVersion::kV5;
  if (text == "7.3") return MatVersion::kV73;
  throw core::InputError(flag + ": expected 5 or 7.3, got \"" + text + "\"");
}

std::unique_ptr<ResultWriter> OpenResultWriter(const std::string& path, const std::vector<ResultColumn>& columns,
                                               const ResultFileOptions& options) {
  switch (ResultFormatOf(path, "-o")) {
    case ResultFormat::kHdf5:
      return OpenHdf5Result(path, columns);
    case ResultFormat::kMat:
      return OpenMatResult(path, columns, options.mat_version);
    case ResultFormat::kCsv:
      break;
  }
  return std::make_unique<CsvResultWriter>(path, columns);
}

BufferedResultWriter::BufferedResultWriter(const std::vector<ResultColumn>& columns) {
  for (const ResultColumn& c : columns) {
    series_.names.push_back(c.name);
    series_.units.push_back(c.unit);
    descriptions_.push_back(c.description);
  }
  series_.columns.assign(columns.size(), {});
}

void BufferedResultWriter::Row(double t, const double* values) {
  series_.t.push_back(t);
  for (size_t k = 0; k < series_.columns.size(); ++k) series_.columns[k].push_back(values[k]);
}

}  // namespace hydromech::solvers
