// Netlist.linearize and Netlist.freqresp (docs/python.md, solvers/linear_model.hpp).
#include <pybind11/complex.h>

#include <cmath>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "python/module_api.hpp"
#include "python/settings.hpp"
#include "solvers/linear_model.hpp"

namespace hydromech::python {

namespace {

struct Linearised {
  solvers::LinearModel model;
  std::vector<solvers::Pole> poles;
  std::string operating_point;
};

/// The model at the operating point `at`; its poles when it has at most max_pole_states states.
Linearised Build(const Netlist& n, const std::string& input, const std::string& output, const py::object& at,
                 int max_pole_states, const py::kwargs& settings) {
  const solvers::LinearRequest request{input, output, AtTime(at), WithSettings(n.net->simulation, settings)};
  const auto reload = [&n](const netlists::Override& extra) {
    std::vector<netlists::Override> overrides = n.overrides;
    overrides.push_back(extra);
    return netlists::LoadNetlistFile(n.path, overrides, DefaultRegistry());
  };
  Linearised l;
  l.operating_point = request.at < 0.0 ? "steady" : "t = " + std::to_string(request.at) + " s";
  py::gil_scoped_release free;
  const std::lock_guard<std::mutex> lock(*n.busy);
  l.model = solvers::BuildLinearModel(*n.net, request, reload);
  if (l.model.sys.n <= max_pole_states) l.poles = solvers::Poles(l.model.sys);
  return l;
}

py::array_t<double> Dense(const solvers::DescriptorSystem& s, const std::vector<double>& values) {
  py::array_t<double> m({s.n, s.n});
  auto a = m.mutable_unchecked<2>();
  for (int i = 0; i < s.n; ++i) {
    for (int j = 0; j < s.n; ++j) a(i, j) = 0.0;
  }
  for (int j = 0; j < s.n; ++j) {
    for (auto k = s.col_ptr[j]; k < s.col_ptr[j + 1]; ++k) a(static_cast<int>(s.row_index[k]), j) += values[k];
  }
  return m;
}

/// rows x cols from row vectors (C: one row per output) or, transposed, from columns (B).
py::array_t<double> Matrix(const std::vector<std::vector<double>>& v, bool transpose) {
  const size_t outer = v.size(), inner = v.empty() ? 0 : v[0].size();
  py::array_t<double> m(transpose ? std::vector<size_t>{inner, outer} : std::vector<size_t>{outer, inner});
  auto a = m.mutable_unchecked<2>();
  for (size_t i = 0; i < outer; ++i) {
    for (size_t j = 0; j < inner; ++j) (transpose ? a(j, i) : a(i, j)) = v[i][j];
  }
  return m;
}

}  // namespace

LinearSystem Linearize(const Netlist& n, const std::string& input, const std::string& output, const py::object& at,
                       int max_pole_states, const py::kwargs& settings) {
  const Linearised l = Build(n, input, output, at, max_pole_states, settings);
  const solvers::DescriptorSystem& s = l.model.sys;
  LinearSystem r;
  r.E = Dense(s, s.E);
  r.A = Dense(s, s.A);
  r.B = Matrix(s.B, true);
  r.C = Matrix(s.C, false);
  r.C_dot = Matrix(s.C_dot, false);
  r.D = Matrix(s.D, false);
  r.x0 = py::array_t<double>(s.y.size(), s.y.data());
  const std::vector<double>& diff = n.net->network->differential();
  py::array_t<bool> d(diff.size());
  for (size_t j = 0; j < diff.size(); ++j) d.mutable_at(j) = diff[j] != 0.0;
  r.differential = d;
  if (s.n <= max_pole_states) {
    py::array_t<std::complex<double>> p(l.poles.size());
    for (size_t k = 0; k < l.poles.size(); ++k) p.mutable_at(k) = l.poles[k].p;
    r.poles = p;
  } else {
    r.poles = py::none();
  }
  r.states = n.net->network->variable_names();
  r.t = s.t;
  r.input = input;
  r.output = output;
  r.input_kind = l.model.input_kind;
  r.operating_point = l.operating_point;
  r.warnings = l.model.warnings;
  return r;
}

namespace {

std::vector<double> Frequencies(const py::object& f_min, const py::object& f_max, int points,
                                const py::object& frequencies) {
  std::vector<double> f;
  if (!frequencies.is_none()) {
    for (const py::handle item : frequencies) {
      f.push_back(Quantity(item, "Hz", "frequencies"));
      if (!(f.back() > 0.0)) throw core::InputError("frequencies: " + py::repr(item).cast<std::string>() + " is not a positive frequency");
    }
    if (f.empty()) throw core::InputError("frequencies: an empty list");
    return f;
  }
  if (f_min.is_none() || f_max.is_none()) throw core::InputError("freqresp: f_min and f_max are required (or frequencies)");
  const double lo = Quantity(f_min, "Hz", "f_min"), hi = Quantity(f_max, "Hz", "f_max");
  if (!(lo > 0.0)) throw core::InputError("f_min: must be positive");
  if (!(hi > lo)) throw core::InputError("f_max: must be above f_min");
  if (points < 2) throw core::InputError("points: expected a whole number >= 2");
  return solvers::LogFrequencies(lo, hi, points);
}

}  // namespace

FrequencyResponse FreqResp(const Netlist& n, const std::string& input, const std::string& output,
                           const py::object& f_min, const py::object& f_max, int points,
                           const py::object& frequencies, const py::object& at, const py::kwargs& settings) {
  const std::vector<double> f = Frequencies(f_min, f_max, points, frequencies);
  const Linearised l = Build(n, input, output, at, -1, settings);
  std::vector<solvers::Complex> g;
  {
    py::gil_scoped_release free;
    for (const auto& gf : solvers::FrequencyResponse(l.model.sys, f)) g.push_back(gf[0][0]);
  }
  const std::vector<double> phase = solvers::UnwrappedPhaseDeg(g);
  py::array_t<std::complex<double>> response(g.size());
  py::array_t<double> mag(g.size()), db(g.size());
  for (size_t i = 0; i < g.size(); ++i) {
    response.mutable_at(i) = g[i];
    mag.mutable_at(i) = std::abs(g[i]);
    db.mutable_at(i) = 20.0 * std::log10(std::abs(g[i]));
  }
  return {py::array_t<double>(f.size(), f.data()), response, mag, db,
          py::array_t<double>(phase.size(), phase.data()), input, output, l.operating_point};
}

}  // namespace hydromech::python
