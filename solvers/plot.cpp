#include "solvers/plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "solvers/output_file.hpp"

namespace hydromech::solvers {

std::string GnuplotQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string AxisLabel(const std::vector<std::string>& names, const std::string& unit) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return unit.empty() ? out : out + " [" + unit + "]";
}

std::string GnuplotScript(const Figure& f, const std::string& png) {
  std::ostringstream g;
  g.precision(17);
  const size_t n = f.panels.size();
  g << "set terminal pngcairo size " << f.width << "," << 80 + f.panel_height * n << " font 'sans,10' noenhanced\n"
    << "set output " << GnuplotQuote(png) << "\nset datafile separator ','\nset grid\nset key left top\n";
  if (f.logx) g << "set logscale x\n";
  g << f.preamble;
  g << "set multiplot layout " << n << ",1 title " << GnuplotQuote(f.title) << "\n"
    << "set xlabel " << GnuplotQuote(f.xlabel) << "\n";
  for (const Panel& p : f.panels) {
    g << "set title " << GnuplotQuote(p.title) << "\nset ylabel " << GnuplotQuote(p.ylabel) << "\n"
      << (p.logy ? "set logscale y\n" : "unset logscale y\n") << (p.curves.size() > 1 ? "set key left top\n" : "unset key\n");
    const bool own = p.x_from < p.x_to;
    if (own || f.x_from < f.x_to) {
      g << "set xrange [" << (own ? p.x_from : f.x_from) << ":" << (own ? p.x_to : f.x_to) << "]\n";
    } else {
      g << "set autoscale x\n";
    }
    g << "plot ";
    for (size_t k = 0; k < p.curves.size(); ++k) {
      const Curve& c = p.curves[k];
      const bool block = !c.file.empty() && c.file[0] == '$';
      g << (k ? ", " : "") << (block ? c.file : GnuplotQuote(c.file)) << " skip 1 using ($" << c.x_column << "/" << c.x_divide << "):($"
        << c.y_column << "/" << c.y_divide << ") with lines lw 1.5 title " << GnuplotQuote(c.title);
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

std::string DrawFigure(const Figure& figure, const std::string& png) {
  const std::string tmp = png + ".tmp";
  std::FILE* gp = ::popen("gnuplot 1>&2", "w");
  if (gp == nullptr) return "cannot run gnuplot (apt-get install gnuplot-nox)";
  std::fputs(GnuplotScript(figure, tmp).c_str(), gp);
  if (::pclose(gp) != 0) {
    std::filesystem::remove(tmp);
    return "gnuplot failed or is not installed (apt-get install gnuplot-nox)";
  }
  std::error_code ec;
  std::filesystem::rename(tmp, png, ec);
  return ec ? "cannot write " + png + ": " + ec.message() : "";
}

}  // namespace hydromech::solvers
