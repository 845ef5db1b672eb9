#pragma once
// Figures of results as gnuplot PNGs (Debian's gnuplot-nox): panels stacked top to bottom,
// each with curves read from CSV files, axis labels with units. The plot command, the
// report and freqresp's Bode plot draw through it.
#include <string>
#include <vector>

namespace hydromech::solvers {

/// One curve: the CSV file (or a datablock of the figure's preamble, "$name"), its 1-based x and y columns, the divisors that turn them
/// into the displayed units (SI value of one display unit over that of one column unit).
struct Curve {
  std::string file;
  int x_column = 1, y_column = 2;
  double x_divide = 1.0, y_divide = 1.0;
  std::string title;
};

struct Panel {
  std::string title, ylabel;
  std::vector<Curve> curves;
  bool logy = false;
  double x_from = 0.0, x_to = 0.0;  // this panel's x range; from == to: the figure's
};

struct Figure {
  std::string title, xlabel;
  std::vector<Panel> panels;
  bool logx = false;
  double x_from = 0.0, x_to = 0.0;  // the x range; from == to: gnuplot's own
  int width = 1000, panel_height = 260;
  std::string preamble;  // gnuplot text before the plots: datablocks ("$result << EOD ... EOD") the curves name
};

/// The gnuplot script that draws the figure into png.
std::string GnuplotScript(const Figure& figure, const std::string& png);
/// Draws the figure into png (written as png.tmp, renamed when gnuplot succeeded).
/// Returns "" on success, else why not (gnuplot missing or failing).
std::string DrawFigure(const Figure& figure, const std::string& png);
/// 'text' quoted for gnuplot.
std::string GnuplotQuote(const std::string& s);

/// An axis label: "p_brake [bar]"; several names of one unit: "p_a, p_b [bar]"; no unit: the names.
std::string AxisLabel(const std::vector<std::string>& names, const std::string& unit);

}  // namespace hydromech::solvers
