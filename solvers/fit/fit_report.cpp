#include "solvers/fit/fit_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/units.hpp"
#include "solvers/output_file.hpp"
#include "solvers/plot.hpp"

namespace hydromech::solvers::fit {

namespace {

namespace fs = std::filesystem;

std::string Number(double v) { return std::isfinite(v) ? core::RoundTripText(v) : "null"; }
std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.5g", v);
  return text;
}

/// A file name of an experiment's name: letters, digits, '-', '_' kept, others '_'.
std::string FileStem(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out.empty() ? "experiment" : out;
}

std::string ParameterJson(const ParameterEstimate& p) {
  std::ostringstream o;
  const double s = p.scale;
  o << "{\"name\": " << JsonString(p.name) << ", \"unit\": " << JsonString(p.unit) << ", \"estimate\": " << Number(p.estimate / s)
    << ", \"standard_error\": " << Number(p.se / s) << ", \"relative_standard_error\": " << Number(p.se / std::abs(p.estimate))
    << ", \"start\": " << Number(p.start / s) << ", \"lower\": " << Number(p.lower > -1e300 ? p.lower / s : NAN)
    << ", \"upper\": " << Number(p.upper < 1e300 ? p.upper / s : NAN) << ", \"truth\": " << Number(p.truth / s)
    << ", \"at_bound\": " << (p.at_bound ? "true" : "false") << ", \"estimate_si\": " << Number(p.estimate)
    << ", \"standard_error_si\": " << Number(p.se) << "}";
  return o.str();
}

std::string ResultJson(const netlists::FitSpec& spec, const FitResult& r) {
  std::ostringstream o;
  o << "{\n  \"name\": " << JsonString(spec.name) << ",\n  \"netlist\": " << JsonString(spec.netlist) << ",\n  \"parameters\": [";
  for (size_t j = 0; j < r.parameters.size(); ++j) o << (j ? ",\n    " : "\n    ") << ParameterJson(r.parameters[j]);
  o << "\n  ],\n  \"correlation\": [";
  const Eigen::MatrixXd& c = r.covariance.correlation;
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    o << (i ? ",\n    [" : "\n    [");
    for (Eigen::Index j = 0; j < c.cols(); ++j) o << (j ? ", " : "") << Number(c(i, j));
    o << "]";
  }
  o << "\n  ],\n  \"condition_number\": " << Number(r.covariance.condition) << ",\n  \"warnings\": [";
  for (size_t k = 0; k < r.warnings.size(); ++k) o << (k ? ",\n    " : "\n    ") << JsonString(r.warnings[k]);
  o << "\n  ],\n  \"residuals\": [";
  for (size_t k = 0; k < r.residuals.size(); ++k) {
    const ColumnResidual& x = r.residuals[k];
    o << (k ? ",\n    " : "\n    ") << "{\"experiment\": " << JsonString(x.experiment) << ", \"column\": " << JsonString(x.column)
      << ", \"unit\": " << JsonString(x.unit) << ", \"points\": " << x.points << ", \"rms\": " << Number(x.rms)
      << ", \"mean\": " << Number(x.mean) << ", \"max_abs\": " << Number(x.max_abs)
      << ", \"rms_over_sigma\": " << Number(x.rms_over_sigma) << "}";
  }
  o << "\n  ],\n  \"points\": " << r.points << ", \"degrees_of_freedom\": " << r.dof << ", \"residual_variance\": " << Number(r.s2)
    << ",\n  \"initial_cost\": " << Number(r.initial_cost) << ", \"cost\": " << Number(r.cost) << ", \"iterations\": " << r.iterations
    << ", \"converged\": " << (r.converged ? "true" : "false") << ",\n  \"termination\": " << JsonString(r.termination)
    << ",\n  \"sensitivities\": " << JsonString(r.sensitivities) << ", \"evaluations\": " << r.evaluations
    << ", \"jacobians\": " << r.jacobians << ", \"polished\": " << (r.polished ? "true" : "false")
    << ", \"optimum_offset_se\": " << Number(r.optimum_offset) << ", \"failed_evaluations\": " << r.failed_evaluations << ", \"solver_steps\": " << r.steps
    << ", \"wall_seconds\": " << Number(r.wall_seconds) << "\n}\n";
  return o.str();
}

/// The table of estimates, the correlations and the warnings, as Markdown.
std::string ResultMarkdown(const netlists::FitSpec& spec, const FitResult& r, const std::vector<std::string>& figures) {
  std::ostringstream o;
  char line[512];
  o << "# Fit: " << spec.name << "\n\nNetlist `" << fs::path(spec.netlist).filename().string() << "`, " << r.points
    << " measured points, " << r.parameters.size() << " parameters, sensitivities: " << r.sensitivities << ".\n"
    << (r.converged ? "Converged" : "**Not converged**") << " in " << r.iterations << " iterations (" << r.evaluations
    << " model evaluations, " << r.jacobians << " of them Jacobians, " << r.failed_evaluations << " failed trial steps), " << Short(r.wall_seconds) << " s; cost "
    << Short(r.initial_cost) << " -> " << Short(r.cost) << ", residual variance s^2 = " << Short(r.s2)
    << " (about 1 when each sigma is the noise level).\n"
    << "The linear model at the estimate puts the optimum " << Short(r.optimum_offset)
    << " standard errors away (the simulations' tolerance noise).\n\n"
    << "| parameter | estimate | standard error | relative | start | truth |\n|---|---|---|---|---|---|\n";
  for (const ParameterEstimate& p : r.parameters) {
    std::snprintf(line, sizeof line, "| %s | %.6g %s | %.3g | %.2g %% | %.6g | %s |\n", p.name.c_str(), p.estimate / p.scale,
                  p.unit.c_str(), p.se / p.scale, 100.0 * p.se / std::abs(p.estimate), p.start / p.scale,
                  std::isfinite(p.truth) ? Number(p.truth / p.scale).c_str() : "");
    o << line;
  }
  o << "\nCorrelation:\n\n|   |";
  for (const ParameterEstimate& p : r.parameters) o << " " << p.name << " |";
  o << "\n|---|";
  for (size_t j = 0; j < r.parameters.size(); ++j) o << "---|";
  o << "\n";
  for (size_t i = 0; i < r.parameters.size(); ++i) {
    o << "| " << r.parameters[i].name << " |";
    for (size_t j = 0; j < r.parameters.size(); ++j) {
      std::snprintf(line, sizeof line, " %+.3f |", r.covariance.correlation(i, j));
      o << line;
    }
    o << "\n";
  }
  o << "\n" << (r.warnings.empty() ? "No warnings.\n" : "Warnings:\n\n");
  for (const std::string& w : r.warnings) o << "- " << w << "\n";
  o << "\n| experiment | column | points | rms | mean | max | rms / sigma |\n|---|---|---|---|---|---|---|\n";
  for (const ColumnResidual& x : r.residuals) {
    std::snprintf(line, sizeof line, "| %s | %s [%s] | %d | %.4g | %.3g | %.4g | %.3f |\n", x.experiment.c_str(),
                  x.column.c_str(), x.unit.c_str(), x.points, x.rms, x.mean, x.max_abs, x.rms_over_sigma);
    o << line;
  }
  for (const std::string& f : figures) o << "\n![" << f << "](" << f << ")\n";
  return o.str();
}

/// An experiment's CSV: one row per measurement time, measured, fitted and residual per column.
std::string ExperimentCsv(const ExperimentModel& m, const std::vector<double>& fitted) {
  const MeasuredPoints& pts = m.points();
  const size_t nc = m.experiment().columns.size();
  std::vector<std::string> names, units;
  for (size_t c = 0; c < nc; ++c) {
    const std::string& col = m.experiment().columns[c].column;
    for (const char* what : {"", "_fitted", "_residual"}) {
      names.push_back(col + what);
      units.push_back(pts.display_unit[c]);
    }
  }
  std::string out = CsvHeader(names, units);
  std::vector<double> row(3 * nc, NAN);
  for (size_t k = 0; k < pts.t.size(); ++k) {
    const size_t c = static_cast<size_t>(pts.column[k]);
    const double s = pts.display_scale[c];
    row[3 * c] = pts.value[k] / s;
    row[3 * c + 1] = fitted[k] / s;
    row[3 * c + 2] = (fitted[k] - pts.value[k]) / s;
    if (k + 1 == pts.t.size() || pts.t[k + 1] != pts.t[k]) {
      out += CsvRow(pts.t[k], row.data(), row.size());
      std::fill(row.begin(), row.end(), NAN);
    }
  }
  return out;
}

Figure ExperimentFigure(const ExperimentModel& m, const std::string& csv) {
  Figure f;
  f.title = "Fit: " + m.experiment().name + ", measured and fitted";
  f.xlabel = "time [s]";
  for (size_t c = 0; c < m.experiment().columns.size(); ++c) {
    const std::string& col = m.experiment().columns[c].column;
    const std::string unit = m.points().display_unit[c];
    const int base = 2 + 3 * static_cast<int>(c);
    Panel values{col, AxisLabel({col}, unit), {{csv, 1, base, 1.0, 1.0, "measured"}, {csv, 1, base + 1, 1.0, 1.0, "fitted"}}};
    Panel residual{col + " residual (fitted - measured)", AxisLabel({col}, unit), {{csv, 1, base + 2, 1.0, 1.0, "residual"}}};
    f.panels.push_back(values);
    f.panels.push_back(residual);
  }
  f.panel_height = 220;
  return f;
}

void Write(const std::string& path, const std::string& text, std::vector<std::string>& written) {
  AtomicFile file(path);
  std::fputs(text.c_str(), file.get());
  file.Commit();
  written.push_back(path);
}

}  // namespace

std::string WrittenValue(double si, const std::string& unit, double scale) {
  return unit.empty() ? core::RoundTripText(si) : core::RoundTripText(si / scale) + " " + unit;
}

std::string FittedNetlist(const netlists::FitSpec& spec, const FitResult& r, const std::string& dir) {
  std::ostringstream o;
  o << "// The netlist with the estimates of `hydromech fit " << fs::path(spec.path).filename().string() << "` ("
    << r.points << " points, s^2 = " << Short(r.s2) << "):\n";
  std::string params;
  std::map<std::string, std::string> components;  // instance -> its params' JSON members
  for (const ParameterEstimate& p : r.parameters) {
    o << "//   " << p.name << " = " << Short(p.estimate / p.scale) << " +- " << Short(p.se / p.scale) << " " << p.unit
      << " (one standard error)\n";
    const std::string value = JsonString(WrittenValue(p.estimate, p.unit, p.scale));
    const size_t dot = p.name.find('.');
    if (dot == std::string::npos) {
      params += (params.empty() ? "" : ", ") + JsonString(p.name) + ": " + value;
    } else {
      std::string& members = components[p.name.substr(0, dot)];
      members += (members.empty() ? "" : ", ") + JsonString(p.name.substr(dot + 1)) + ": " + value;
    }
  }
  const std::string base = fs::relative(spec.netlist, fs::absolute(dir)).generic_string();
  o << "{\n  \"extends\": " << JsonString(base) << ",\n  \"parameters\": {" << params << "}";
  if (!components.empty()) {
    o << ",\n  \"components\": {";
    bool first = true;
    for (const auto& [name, members] : components) {
      o << (first ? "\n    " : ",\n    ") << JsonString(name) << ": {\"params\": {" << members << "}}";
      first = false;
    }
    o << "\n  }";
  }
  o << "\n}\n";
  return o.str();
}

std::vector<std::string> WriteFitReport(const netlists::FitSpec& spec, const std::vector<ExperimentModel>& models,
                                        const FitResult& result, const std::string& dir, std::vector<std::string>& notes) {
  fs::create_directories(dir);
  std::vector<std::string> written, figures;
  for (size_t e = 0; e < models.size(); ++e) {
    const std::string stem = FileStem(models[e].experiment().name);
    const std::string csv = (fs::path(dir) / (stem + ".csv")).string();
    Write(csv, ExperimentCsv(models[e], result.fitted[e]), written);
    const std::string png = (fs::path(dir) / (stem + ".png")).string();
    const std::string failed = DrawFigure(ExperimentFigure(models[e], csv), png);
    if (failed.empty()) {
      written.push_back(png);
      figures.push_back(stem + ".png");
    } else {
      notes.push_back("no figure " + png + ": " + failed);
    }
  }
  Write((fs::path(dir) / "fitted.json").string(), FittedNetlist(spec, result, dir), written);
  Write((fs::path(dir) / "fit.json").string(), ResultJson(spec, result), written);
  Write((fs::path(dir) / "fit.md").string(), ResultMarkdown(spec, result, figures), written);
  return written;
}

}  // namespace hydromech::solvers::fit
