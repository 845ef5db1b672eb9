#include "solvers/report.hpp"

#include "solvers/plot.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/errors.hpp"
#include "netlists/expression.hpp"
#include "solvers/output_file.hpp"

namespace hydromech::solvers {

namespace {

using Status = MetricResult::Status;

std::string Format(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// A time bound of a plot: a quantity or an expression over the parameters.
double TimeOf(const std::string& text, const std::map<std::string, core::Quantity>& parameters,
              const std::string& path) {
  try {
    const core::Quantity q =
        netlists::EvaluateQuantityOrExpression(text, [&](const std::string& n) -> std::optional<core::Quantity> {
          const auto it = parameters.find(n);
          return it == parameters.end() ? std::nullopt : std::optional(it->second);
        });
    return core::ToSi(q, core::ParseUnit("s"), text);
  } catch (const core::InputError& e) {
    throw core::InputError(path + ": " + e.what());
  }
}

std::string Limits(const MetricResult& m) {
  const double s = core::ParseUnit(m.unit).scale;
  if (std::isnan(m.min) && std::isnan(m.max)) return "";
  if (std::isnan(m.min)) return "<= " + Format(m.max / s);
  if (std::isnan(m.max)) return ">= " + Format(m.min / s);
  return Format(m.min / s) + " .. " + Format(m.max / s);
}

}  // namespace

bool AllLimitsMet(const std::vector<MetricResult>& metrics) {
  for (const MetricResult& m : metrics) {
    const bool limited = !std::isnan(m.min) || !std::isnan(m.max);
    if (m.status == Status::kFail || (limited && m.status == Status::kUndefined)) return false;
  }
  return true;
}

namespace {

void WriteJson(const ReportInput& in, const std::string& path) {
  AtomicFile f(path);
  std::FILE* o = f.get();
  std::fprintf(o, "{\n  \"netlist\": %s,\n  \"name\": %s,\n  \"description\": %s,\n  \"overrides\": [",
               JsonString(in.netlist).c_str(), JsonString(in.name).c_str(), JsonString(in.description).c_str());
  for (size_t i = 0; i < in.overrides.size(); ++i) std::fprintf(o, "%s%s", i ? ", " : "", JsonString(in.overrides[i]).c_str());
  std::fprintf(o, "],\n  \"passed\": %s,\n  \"solver\": %s,\n  \"metrics\": [", AllLimitsMet(in.metrics) ? "true" : "false",
               JsonString(in.solver_summary).c_str());
  for (size_t i = 0; i < in.metrics.size(); ++i) {
    const MetricResult& m = in.metrics[i];
    std::fprintf(o,
                 "%s\n    {\"name\": %s, \"value\": %s, \"unit\": %s, \"display\": %s, \"min\": %s, \"max\": %s, "
                 "\"status\": %s, \"note\": %s, \"doc\": %s}",
                 i ? "," : "", JsonString(m.name).c_str(), JsonNumber(m.value).c_str(), JsonString(m.unit).c_str(),
                 JsonNumber(m.display).c_str(), JsonNumber(m.min).c_str(), JsonNumber(m.max).c_str(),
                 JsonString(StatusName(m.status)).c_str(), JsonString(m.note).c_str(), JsonString(m.doc).c_str());
  }
  std::fprintf(o, "\n  ]\n}\n");
  f.Commit();
}

/// A gnuplot datablock of the series as the result CSV's lines (gnuplot reads no HDF5 or MAT).
std::string InlineSeries(const std::string& name, const Series& series) {
  std::string block = name + " << EOD\n" + CsvHeader(series.names, series.units);
  std::vector<double> row(series.names.size());
  for (size_t i = 0; i < series.t.size(); ++i) {
    for (size_t k = 0; k < row.size(); ++k) row[k] = series.columns[k][i];
    block += CsvRow(series.t[i], row.data(), row.size());
  }
  return block + "EOD\n";
}

/// The figure of the report's plots: one panel each, columns in their display units.
Figure ReportFigure(const ReportInput& in) {
  const ReportSpec& spec = *in.spec;
  Figure fig;
  fig.title = spec.title.empty() ? in.name : spec.title;
  fig.xlabel = "time [s]";
  const std::string data = in.csv_result ? in.csv : "$result";  // gnuplot reads no HDF5 or MAT: the rows inline
  if (!in.csv_result) fig.preamble = InlineSeries("$result", *in.series);
  for (size_t p = 0; p < spec.plots.size(); ++p) {
    const PlotSpec& plot = spec.plots[p];
    const std::string where = "report.plots[" + std::to_string(p) + "]";
    Panel panel;
    panel.title = plot.title;
    panel.x_from = plot.from.empty() ? in.series->t.front() : TimeOf(plot.from, *in.parameters, where + ".from");
    panel.x_to = plot.to.empty() ? in.series->t.back() : TimeOf(plot.to, *in.parameters, where + ".to");
    std::vector<std::string> names;
    for (const auto& [column, unit] : plot.y) {
      size_t index = 0;
      while (index < in.series->names.size() && in.series->names[index] != column) ++index;
      const double divide = core::ParseUnit(unit).scale / in.series->SiScale(column);
      panel.curves.push_back({data, 1, static_cast<int>(index) + 2, 1.0, divide, column + " [" + unit + "]"});
      names.push_back(column);
    }
    panel.ylabel = plot.y.empty() ? "" : AxisLabel(names, plot.y.front().second);
    fig.panels.push_back(panel);
  }
  return fig;
}

/// Runs gnuplot on the script; "" on success, else why not.
std::string Plot(const ReportInput& in, const std::string& stem) {
  if (in.spec->plots.empty()) return "no plots in the netlist's \"report\"";
  const std::string script = stem + ".gp", png = stem + ".png";
  {
    AtomicFile f(script);
    std::fputs(GnuplotScript(ReportFigure(in), png).c_str(), f.get());
    f.Commit();
  }
  const std::string cmd = "gnuplot " + GnuplotQuote(script) + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed or is not installed (apt-get install gnuplot-nox)";
  return "";
}

void WriteMarkdown(const ReportInput& in, const std::string& path, const std::string& png, const std::string& no_plot) {
  AtomicFile f(path);
  std::FILE* o = f.get();
  const std::string title = in.spec->title.empty() ? in.name : in.spec->title;
  std::fprintf(o, "# %s\n\n%s\n\n- netlist: `%s`\n", title.c_str(), in.description.c_str(), in.netlist.c_str());
  for (const std::string& s : in.overrides) std::fprintf(o, "- `--set %s`\n", s.c_str());
  std::fprintf(o, "- result: `%s`\n- solver: %s\n- check: **%s**\n\n", in.csv.c_str(), in.solver_summary.c_str(),
               AllLimitsMet(in.metrics) ? "all limits met" : "LIMITS FAILED");
  std::fprintf(o, "| figure | value | unit | limits | status | what |\n|---|---|---|---|---|---|\n");
  for (const MetricResult& m : in.metrics) {
    const std::string status = std::string(StatusName(m.status)) + (m.note.empty() ? "" : " (" + m.note + ")");
    std::fprintf(o, "| %s | %s | %s | %s | %s | %s |\n", m.name.c_str(), Format(m.display).c_str(), m.unit.c_str(),
                 Limits(m).c_str(), status.c_str(), m.doc.c_str());
  }
  if (no_plot.empty()) {
    std::fprintf(o, "\n![%s](%s)\n", title.c_str(), std::filesystem::path(png).filename().c_str());
  } else {
    std::fprintf(o, "\n(no plot: %s)\n", no_plot.c_str());
  }
  f.Commit();
}

}  // namespace

void CheckReport(const ReportSpec& spec, const std::vector<std::string>& columns,
                 const std::map<std::string, core::Quantity>& parameters) {
  for (size_t p = 0; p < spec.plots.size(); ++p) {
    const PlotSpec& plot = spec.plots[p];
    const std::string where = "report.plots[" + std::to_string(p) + "]";
    for (size_t k = 0; k < plot.y.size(); ++k) {
      const std::string at = where + ".y[" + std::to_string(k) + "]";
      if (std::find(columns.begin(), columns.end(), plot.y[k].first) == columns.end()) {
        throw core::InputError(at + ": no output named \"" + plot.y[k].first + "\"");
      }
      try {
        core::ParseUnit(plot.y[k].second);
      } catch (const core::InputError& e) {
        throw core::InputError(at + ": " + e.what());
      }
    }
    if (!plot.from.empty()) TimeOf(plot.from, parameters, where + ".from");
    if (!plot.to.empty()) TimeOf(plot.to, parameters, where + ".to");
  }
}

std::vector<std::string> WriteReport(const ReportInput& in, const std::string& stem) {
  const std::string no_plot = Plot(in, stem);
  const std::string json = stem + ".report.json", md = stem + ".report.md", png = stem + ".png";
  WriteJson(in, json);
  WriteMarkdown(in, md, png, no_plot);
  std::vector<std::string> out{json, md};
  if (no_plot.empty()) out.push_back(png);
  return out;
}

std::string MetricsTable(const std::vector<MetricResult>& metrics) {
  std::ostringstream s;
  for (const MetricResult& m : metrics) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-22s %12s %-8s %-18s %s%s\n", m.name.c_str(), Format(m.display).c_str(),
                  m.unit.c_str(), Limits(m).c_str(), StatusName(m.status), m.note.empty() ? "" : (" (" + m.note + ")").c_str());
    s << line;
  }
  s << (AllLimitsMet(metrics) ? "  all limits met\n" : "  LIMITS FAILED\n");
  return s.str();
}

}  // namespace hydromech::solvers
