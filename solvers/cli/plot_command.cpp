// hydromech plot RESULT.csv... [--y NAME[:UNIT][+NAME[:UNIT]...]]... [--x NAME[:UNIT]] [-o OUT.png]
// One panel per --y (members joined by + share it), every result file overlaid in each;
// axis labels in the display units asked for (the columns' own units otherwise).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "core/units.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"
#include "solvers/output_file.hpp"
#include "solvers/plot.hpp"

namespace hydromech::cli {

namespace {

struct PlotArguments {
  std::vector<std::string> panels;  // "p_brake:bar+p_supply:bar"
  std::string x = "time", out, title, script;
  std::string from, to;
  bool logx = false;
};

const CommandSpec<PlotArguments>& PlotSpec() {
  using A = PlotArguments;
  static const CommandSpec<A> spec{
      "plot", "RESULT.csv [RESULT2.csv ...] [options]",
      "draws result columns with gnuplot into a PNG: one panel per --y, every file overlaid (to compare runs)",
      {{{"--y"}, "NAME[:UNIT][+NAME...]", "a panel: columns in a display unit (p_brake:bar+p_supply:bar); repeatable; "
                                          "default every column in its own panel",
        [](A& a, const std::string& v) { a.panels.push_back(v); }},
       {{"--x"}, "NAME[:UNIT]", "the x axis (default time, in s)", [](A& a, const std::string& v) { a.x = v; }},
       {{"-o", "--out"}, "OUT.png", "the picture (default the first result's name .png)",
        [](A& a, const std::string& v) { a.out = v; }},
       {{"--title"}, "TEXT", "the figure's title (default the result files)", [](A& a, const std::string& v) { a.title = v; }},
       {{"--from"}, "X", "the x range's start, in the x axis' unit", [](A& a, const std::string& v) { a.from = v; }},
       {{"--to"}, "X", "the x range's end", [](A& a, const std::string& v) { a.to = v; }},
       {{"--logx"}, "", "logarithmic x axis", [](A& a, const std::string&) { a.logx = true; }},
       {{"--gnuplot"}, "FILE.gp", "also write the gnuplot script (to restyle the figure)",
        [](A& a, const std::string& v) { a.script = v; }}},
      false, ""};
  return spec;
}

struct Result {
  std::string path;
  std::vector<std::string> names, units;  // names[0] = "time"
};

Result ReadHeader(const std::string& path) {
  const solvers::Series s = solvers::ReadCsv(path);
  Result r{path, {"time"}, {"s"}};
  r.names.insert(r.names.end(), s.names.begin(), s.names.end());
  r.units.insert(r.units.end(), s.units.begin(), s.units.end());
  return r;
}

/// A column "NAME[:UNIT]" of a result: its 1-based index, the divisor to the display unit, the unit shown.
struct Column {
  int index = 0;
  double divide = 1.0;
  std::string name, unit;
};

Column Find(const Result& r, const std::string& item) {
  const size_t colon = item.rfind(':');
  Column c;
  c.name = item.substr(0, colon);
  const std::string want = colon == std::string::npos ? "" : item.substr(colon + 1);
  size_t k = 0;
  while (k < r.names.size() && r.names[k] != c.name) ++k;
  if (k == r.names.size()) {
    throw core::InputError("plot: no column '" + c.name + "' in " + r.path + core::DidYouMean(c.name, r.names));
  }
  c.index = static_cast<int>(k) + 1;
  c.unit = want.empty() ? r.units[k] : want;
  if (!want.empty()) {
    try {
      c.divide = core::DisplayScale(want, r.units[k]) / (r.units[k].empty() ? 1.0 : core::ParseUnit(r.units[k]).scale);
    } catch (const core::InputError& e) {
      throw core::InputError("plot: " + item + ": the column is in " + r.units[k] + ": " + e.what());
    }
  }
  return c;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t p = s.find(sep); p != std::string::npos; p = s.find(sep, start)) {
    out.push_back(s.substr(start, p - start));
    start = p + 1;
  }
  out.push_back(s.substr(start));
  return out;
}

solvers::Panel MakePanel(const std::vector<Result>& results, const std::string& spec, const std::string& x) {
  solvers::Panel panel;
  std::vector<std::string> names, units;
  for (const std::string& member : Split(spec, '+')) {
    for (const Result& r : results) {
      const Column xc = Find(r, x), yc = Find(r, member);
      std::string title = yc.name;
      if (results.size() > 1) title += " (" + std::filesystem::path(r.path).stem().string() + ")";
      panel.curves.push_back({r.path, xc.index, yc.index, xc.divide, yc.divide, title});
      if (&r == &results.front()) names.push_back(yc.name), units.push_back(yc.unit);
    }
  }
  bool one_unit = true;
  for (const std::string& u : units) one_unit &= u == units.front();
  if (one_unit) {
    panel.ylabel = solvers::AxisLabel(names, units.front());
  } else {
    for (size_t k = 0; k < names.size(); ++k) {
      panel.ylabel += (k ? ", " : "") + solvers::AxisLabel({names[k]}, units[k]);
    }
  }
  return panel;
}

}  // namespace

int Plot(const std::vector<std::string>& args) {
  PlotArguments a;
  std::vector<std::string> files;
  if (!ParseCommand(PlotSpec(), args, a, files, nullptr)) {
    std::fputs(CommandHelp(PlotSpec()).c_str(), stdout);
    return 0;
  }
  if (files.empty()) throw core::InputError("plot: missing RESULT.csv (hydromech plot --help)");
  std::vector<Result> results;
  for (const std::string& f : files) results.push_back(ReadHeader(f));
  if (a.panels.empty()) {
    for (size_t k = 1; k < results[0].names.size(); ++k) a.panels.push_back(results[0].names[k]);
  }
  solvers::Figure fig;
  const Column xc = Find(results[0], a.x);
  fig.xlabel = solvers::AxisLabel({xc.name}, xc.unit);
  fig.logx = a.logx;
  for (const std::string& f : files) fig.title += (fig.title.empty() ? "" : " vs ") + f;
  if (!a.title.empty()) fig.title = a.title;
  if (!a.from.empty()) fig.x_from = ParseQuantityArgument("--from", a.from, "1");
  if (!a.to.empty()) fig.x_to = ParseQuantityArgument("--to", a.to, "1");
  for (const std::string& p : a.panels) fig.panels.push_back(MakePanel(results, p, a.x));
  const std::string out = a.out.empty() ? (std::filesystem::path(files[0]).replace_extension(".png")).string() : a.out;
  const std::string failed = solvers::DrawFigure(fig, out);
  if (!a.script.empty()) {
    solvers::AtomicFile gp(a.script);
    std::fputs(solvers::GnuplotScript(fig, out).c_str(), gp.get());
    gp.Commit();
  }
  if (!failed.empty()) throw core::SolverError("plot: " + failed);
  std::fprintf(stderr, "wrote %s\n", out.c_str());
  return 0;
}

}  // namespace hydromech::cli
