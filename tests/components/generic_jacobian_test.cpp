// The generic tests every registered component type gets: the AD Jacobian
// equals central finite differences at random admissible points (relative
// 1e-6; where the step 1e-6 falls short inside a narrow C1 smoothing zone, their
// Richardson extrapolation), and the declared local sparsity (DeclarePattern) contains
// every nonzero.
// Each sample is evaluated
//  - in every connection of its ports that the component accepts (Start): all
//    connected, each subset of the optional inputs left unconnected (the parameter
//    fallback of a source or valve), each physical port alone unconnected (a plugged
//    servo-valve port);
//  - free (no held modes) and with held modes drawn from each mode's values (0, 1 and
//    NaN = released, or the sample's), so that a held branch is also evaluated beyond
//    its guard, where the solver continues it until the root is located;
//  - at random times, and at each of its breakpoints with and without the left limit.
// Per type, every optional input must have been left unconnected somewhere, and every
// mode must have been seen on both sides of its guard in each held value and on both
// branches of a free evaluation: a sample that never reaches a branch fails the test
// instead of leaving the branch unchecked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "component_samples.hpp"
#include "components/register.hpp"

namespace hydromech {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kTrials = 20;
constexpr int kHeldDrawsPerTrial = 4;

double Nominal(const core::ComponentBase& c, int k) {
  if (k < c.num_ports()) return core::AcrossNominal(c.declaration().ports[k].domain);
  return c.vars()[k - c.num_ports()].nominal;
}

bool IsOptionalInput(const core::ComponentBase& c, int port) {
  const core::PortDecl& p = c.declaration().ports[port];
  return p.optional && p.domain == core::Domain::kSignalIn;
}

/// An optional input left unconnected: the network reads no value for its slot (0).
bool Unread(const core::ComponentBase& c, int k) { return k < c.num_ports() && IsOptionalInput(c, k) && !c.Connected(k); }

/// A fluid whose bulk modulus depends on the pressure (entrained air, 3.49, and the
/// tangent liquid law), so that every capacitance's dependence on p is checked too.
core::Fluid PressureDependentFluid() {
  core::Fluid f;
  f.R = 0.005;
  f.air = core::AirModel::kChoExp;
  f.liquid = core::LiquidBulkModel::kTangent;
  return f;
}

TEST(GenericComponentTest, EveryTypeHasASample) {
  for (const auto& [type, entry] : DefaultRegistry().entries()) {
    EXPECT_TRUE(testing::ComponentSamples().count(type)) << type << ": add a sample to tests/components/samples_*.cpp";
  }
}

/// Port connections to try: every subset of the optional inputs unconnected (all
/// physical ports connected), then each physical port alone unconnected. The first is
/// all connected.
std::vector<std::vector<bool>> Connections(const core::ComponentBase& c) {
  std::vector<int> optional;
  for (int p = 0; p < c.num_ports(); ++p) {
    if (IsOptionalInput(c, p)) optional.push_back(p);
  }
  std::vector<std::vector<bool>> out;
  for (unsigned subset = 0; subset < (1u << optional.size()); ++subset) {
    std::vector<bool> connected(c.num_ports(), true);
    for (size_t i = 0; i < optional.size(); ++i) connected[optional[i]] = !(subset & (1u << i));
    out.push_back(connected);
  }
  for (int p = 0; p < c.num_ports(); ++p) {
    if (!core::IsPhysical(c.declaration().ports[p].domain)) continue;
    out.emplace_back(c.num_ports(), true);
    out.back()[p] = false;
  }
  return out;
}

/// Connects as given; false when the component rejects it where the network would
/// (an alternative "A, or d, or the input area" left open; a Sum's inputs must match its signs).
bool Connect(core::ComponentBase& c, const std::vector<bool>& connected) {
  for (int p = 0; p < c.num_ports(); ++p) c.SetConnected(p, connected[p]);
  std::vector<double> y(c.num_locals()), yp(c.num_locals());
  try {
    c.CheckAlternatives();
    c.CheckConnections();
    c.StartInto(y.data(), yp.data());
  } catch (const core::InputError&) {
    return false;
  }
  return true;
}

/// Which branches the samples of one type reached, and which optional inputs they
/// left unconnected.
class Coverage {
 public:
  void Unconnected(const core::ComponentBase& c) {
    for (int p = 0; p < c.num_ports(); ++p) unconnected_[p] += Unread(c, p) ? 1 : 0;
  }
  /// The guards recorded by one evaluation; modes nullptr: free (Switch records +-1).
  void Guards(const double* modes, const std::vector<double>& guards) {
    for (size_t k = 0; k < guards.size(); ++k) {
      if (std::isnan(guards[k])) continue;  // not reached by this branch (or released)
      const double held = modes == nullptr ? kNaN : modes[k];
      ++seen_[{static_cast<int>(k), modes == nullptr, held, guards[k] > 0.0}];
      if (modes == nullptr) free_recorded_.insert(static_cast<int>(k));
    }
  }
  void Held(const double* modes, int num_modes) {
    for (int k = 0; k < num_modes; ++k) {
      if (!std::isnan(modes[k])) held_values_[k].insert(modes[k]);
    }
  }

  /// Failures: an optional input never unconnected, a branch never reached.
  std::vector<std::string> Missing(const core::ComponentBase& c, const std::set<int>& unguarded) const {
    std::vector<std::string> out;
    for (int p = 0; p < c.num_ports(); ++p) {
      const auto it = unconnected_.find(p);
      if (IsOptionalInput(c, p) && (it == unconnected_.end() || it->second == 0)) {
        out.push_back("optional input '" + c.declaration().ports[p].name + "' never left unconnected");
      }
    }
    for (int k = 0; k < c.num_modes(); ++k) {
      if (!unguarded.count(k)) MissingBranches(k, c.declaration().modes[k].name, out);
    }
    return out;
  }

 private:
  /// Mode k: each held value on both sides of its guard; a Switch (its free evaluation
  /// records +-1) both on and off when free.
  void MissingBranches(int k, const std::string& name, std::vector<std::string>& out) const {
    const auto held = held_values_.find(k);
    if (held == held_values_.end()) out.push_back("mode " + name + " never held");
    for (double v : held == held_values_.end() ? std::set<double>{} : held->second) {
      for (bool positive : {true, false}) {
        if (seen_.count({k, false, v, positive})) continue;
        std::ostringstream s;
        s << "mode " << name << " held at " << v << ": never evaluated with its guard " << (positive ? "> 0" : "< 0");
        out.push_back(s.str());
      }
    }
    for (bool on : {true, false}) {
      if (free_recorded_.count(k) && seen_.count({k, true, kNaN, on}) == 0) {
        out.push_back("mode " + name + " never " + (on ? "on" : "off") + " in a free evaluation");
      }
    }
  }

  struct Key {
    int mode;
    bool free;
    double held;  // NaN when free or released
    bool positive;
    bool operator<(const Key& o) const {
      const auto tie = [](const Key& k) {
        return std::tuple(k.mode, k.free, std::isnan(k.held), std::isnan(k.held) ? 0.0 : k.held, k.positive);
      };
      return tie(*this) < tie(o);
    }
  };
  std::map<int, int> unconnected_;
  std::map<Key, int> seen_;
  std::set<int> free_recorded_;
  std::map<int, std::set<double>> held_values_;
};

/// Where one evaluation happens: time, left limit, held modes (nullptr: free).
struct Where {
  double t;
  bool left;
  const double* modes;
  std::string what;  // for the messages
};

/// Central differences of every row in column `col` of y (pass 0) or y' (pass 1) with
/// the step h; `size` (optional) gets |F| at both points, the scale of their round-off.
std::vector<double> Differences(const core::ComponentBase& c, const Where& w, std::vector<double> y,
                                std::vector<double> yp, int pass, int col, double h, std::vector<double>* size) {
  const int n = c.num_locals();
  std::vector<double> fp(n), fm(n), d(n);
  std::vector<double>& x = pass == 0 ? y : yp;
  const double x0 = x[col];
  x[col] = x0 + h;
  c.EvalResidual(w.t, w.left, w.modes, y.data(), yp.data(), fp.data());
  x[col] = x0 - h;
  c.EvalResidual(w.t, w.left, w.modes, y.data(), yp.data(), fm.data());
  if (size != nullptr) size->resize(n);
  for (int r = 0; r < n; ++r) {
    d[r] = (fp[r] - fm[r]) / (2.0 * h);
    if (size != nullptr) (*size)[r] = std::abs(fp[r]) + std::abs(fm[r]);
  }
  return d;
}

/// The existing assertions at one point: jets equal the double residual, AD equals
/// central differences (relative 1e-6 with a floor from the size of the row's terms),
/// every nonzero inside the declared pattern; an unconnected input's column is zero.
void ExpectJacobianMatches(const std::string& type, const core::ComponentBase& c, const Where& w,
                           const std::vector<double>& y, const std::vector<double>& yp) {
  const int n = c.num_locals();
  const core::Pattern pattern = c.LocalPattern();
  std::vector<double> f(n), size;
  std::vector<core::Jet> work(2 * n), jf(n);
  c.EvalResidual(w.t, w.left, w.modes, y.data(), yp.data(), f.data());
  // dF/dy and dF/dy' side by side (the set-up's and the linear analysis' seeding).
  std::vector<double> dy(static_cast<size_t>(n) * n), dyp(dy.size());
  c.LocalJacobians(w.t, w.left, w.modes, y.data(), yp.data(), dy.data(), dyp.data(), work.data(), jf.data());
  for (int pass = 0; pass < 2; ++pass) {
    for (int col = 0; col < n; ++col) {
      c.EvalJets(w.t, w.left, w.modes, y.data(), yp.data(), pass == 0 ? 1.0 : 0.0, pass == 0 ? 0.0 : 1.0,
                 col - col % core::kDualWidth, 0, work.data(), jf.data());
      const double h = 1e-6 * std::max(std::abs((pass == 0 ? y : yp)[col]), Nominal(c, col));
      const std::vector<double> d = Differences(c, w, y, yp, pass, col, h, &size);
      const std::vector<double> d_half = Differences(c, w, y, yp, pass, col, 0.5 * h, nullptr);
      for (int r = 0; r < n; ++r) {
        // Equal up to round-off: the jets divide by multiplying with the reciprocal (an ulp
        // from double division), which a cancellation of terms (q_o - q_c) makes visible.
        EXPECT_NEAR(jf[r].v, f[r], 1e-12 * (std::abs(f[r]) + size[r]))
            << "jet value differs from the double residual, row " << r << ", " << w.what;
        const double ad = jf[r].d[col % core::kDualWidth];
        const double side_by_side = (pass == 0 ? dy : dyp)[static_cast<size_t>(r) * n + col];
        EXPECT_NEAR(side_by_side, ad, 1e-14 * std::abs(ad))
            << type << (pass == 0 ? " dF/dy" : " dF/dy'") << " side by side, row " << r << " col " << col;
        const double floor = 1e-9 * (std::abs(f[r]) + size[r]) / Nominal(c, col) + 1e-300;
        // Central differences err by h^2 f'''/6, more than 1e-6 inside a narrow smoothing
        // zone (a C1 stop 1e-6 m wide); the Richardson extrapolation with h/2 cancels that.
        const double richardson = (4.0 * d_half[r] - d[r]) / 3.0;
        const double fd = std::abs(ad - d[r]) <= 1e-6 * std::abs(d[r]) + floor ? d[r] : richardson;
        EXPECT_NEAR(ad, fd, 1e-6 * std::abs(fd) + floor)
            << type << (pass == 0 ? " dF/dy" : " dF/dy'") << " row " << r << " col " << col << ", " << w.what;
        if (ad != 0.0) {
          EXPECT_TRUE(pattern.May(r, col)) << type << ": nonzero outside the declared pattern at (" << r << ", " << col
                                           << "), " << w.what;
        }
        if (Unread(c, col)) {
          EXPECT_EQ(d[r], 0.0) << type << ": reads the unconnected input " << col << ", " << w.what;
        }
      }
    }
  }
}

/// Random locals: nominal * U(range) per slot (default -2..2); an unconnected input 0.
void DrawState(std::mt19937& rng, const core::ComponentBase& c, const testing::ComponentSample& sample,
               std::vector<double>& y, std::vector<double>& yp) {
  for (int k = 0; k < c.num_locals(); ++k) {
    const auto range = sample.RangeOf(k, c.num_ports());
    std::uniform_real_distribution<double> u(range.first, range.second);
    y[k] = Nominal(c, k) * u(rng);
    yp[k] = Nominal(c, k) * u(rng);
    if (Unread(c, k)) y[k] = yp[k] = 0.0;
  }
}

/// Held modes: each drawn from its values (the sample's, or 0, 1 and NaN = released).
std::vector<double> DrawModes(std::mt19937& rng, const core::ComponentBase& c, const testing::ComponentSample& sample) {
  std::vector<double> modes(c.num_modes());
  for (int k = 0; k < c.num_modes(); ++k) {
    const auto it = sample.mode_values.find(k);
    const std::vector<double> values = it != sample.mode_values.end() ? it->second : std::vector<double>{0.0, 1.0, kNaN};
    modes[k] = values[std::uniform_int_distribution<size_t>(0, values.size() - 1)(rng)];
  }
  return modes;
}

/// Evaluates at one point: the guards for the coverage, then the Jacobian checks.
void CheckPoint(const std::string& type, const core::ComponentBase& c, const Where& w, const std::vector<double>& y,
                const std::vector<double>& yp, Coverage& coverage) {
  if (c.num_modes() > 0) {
    std::vector<double> f(c.num_locals()), guards(c.num_modes(), kNaN);
    c.EvalResidual(w.t, w.left, w.modes, y.data(), yp.data(), f.data(), guards.data());
    coverage.Guards(w.modes, guards);
    if (w.modes != nullptr) coverage.Held(w.modes, c.num_modes());
    // The solver's guards-only evaluation (a component may return after its last Switch)
    // records the same guards, bit for bit.
    std::vector<double> only(c.num_modes(), kNaN);
    c.EvalGuards(w.t, w.left, w.modes, y.data(), yp.data(), f.data(), only.data());
    for (int k = 0; k < c.num_modes(); ++k) {
      if (std::isnan(guards[k])) {
        EXPECT_TRUE(std::isnan(only[k])) << type << ": guards only, mode " << k << " at " << w.what;
      } else {
        EXPECT_EQ(only[k], guards[k]) << type << ": guards only, mode " << k << " at " << w.what;
      }
    }
  }
  ExpectJacobianMatches(type, c, w, y, yp);
}

/// One state: free, then with a few held modes drawn.
void CheckState(const std::string& type, const core::ComponentBase& c, const testing::ComponentSample& sample,
                std::mt19937& rng, double t, bool left, Coverage& coverage) {
  std::vector<double> y(c.num_locals()), yp(c.num_locals());
  DrawState(rng, c, sample, y, yp);
  std::ostringstream at;
  at << "t = " << t << (left ? " (left limit)" : "");
  CheckPoint(type, c, {t, left, nullptr, at.str() + ", free modes"}, y, yp, coverage);
  for (int draw = 0; c.num_modes() > 0 && draw < kHeldDrawsPerTrial; ++draw) {
    const std::vector<double> modes = DrawModes(rng, c, sample);
    std::ostringstream held;
    held << at.str() << ", held modes";
    for (double m : modes) held << " " << m;
    CheckPoint(type, c, {t, left, modes.data(), held.str()}, y, yp, coverage);
  }
}

/// Random times, then each breakpoint in [0, 3] approached from both sides.
void CheckConnection(const std::string& type, const core::ComponentBase& c, const testing::ComponentSample& sample,
                     std::mt19937& rng, Coverage& coverage) {
  for (int trial = 0; trial < kTrials; ++trial) CheckState(type, c, sample, rng, 0.3 + 0.1 * trial, false, coverage);
  std::vector<double> breakpoints;
  c.Breakpoints(0.0, 3.0, breakpoints);
  for (double tb : breakpoints) {
    if (tb < 0.0 || tb > 3.0) continue;
    for (bool left : {false, true}) CheckState(type, c, sample, rng, tb, left, coverage);
  }
}

std::string Describe(const core::ComponentBase& c, const std::vector<bool>& connected) {
  std::string s = "unconnected:";
  for (int p = 0; p < c.num_ports(); ++p) {
    if (!connected[p]) s += " " + c.declaration().ports[p].name;
  }
  return s == "unconnected:" ? "all ports connected" : s;
}

/// One sample in every connection of its ports that the component accepts.
void CheckSample(const std::string& type, core::ComponentBase& c, const testing::ComponentSample& sample,
                 std::mt19937& rng, Coverage& coverage) {
  bool first = true;  // all connected: evaluated even where Start objects (as before)
  for (const std::vector<bool>& connected : Connections(c)) {
    if (!Connect(c, connected) && !first) continue;
    first = false;
    SCOPED_TRACE(Describe(c, connected));
    coverage.Unconnected(c);
    CheckConnection(type, c, sample, rng, coverage);
  }
}

class JacobianTest : public ::testing::TestWithParam<std::string> {};

TEST_P(JacobianTest, MatchesCentralDifferencesAndDeclaredPattern) {
  const std::string type = GetParam();
  const core::Registry::Entry* entry = DefaultRegistry().Find(type);
  ASSERT_NE(entry, nullptr);
  const auto samples = testing::ComponentSamples().find(type);
  ASSERT_NE(samples, testing::ComponentSamples().end()) << "no sample for " << type;
  std::mt19937 rng(42);
  Coverage coverage;
  std::set<int> unguarded;
  std::unique_ptr<core::ComponentBase> last;
  int sample_index = 0;
  for (const testing::ComponentSample& sample : samples->second) {
    SCOPED_TRACE("sample " + std::to_string(sample_index++));
    core::Parameters params = core::BuildParameters(*entry->declaration, "c", "components.c", sample.values,
                                                    PressureDependentFluid());
    last = entry->create(params);
    unguarded.insert(sample.unguarded_modes.begin(), sample.unguarded_modes.end());
    CheckSample(type, *last, sample, rng, coverage);
  }
  for (const std::string& missing : coverage.Missing(*last, unguarded)) {
    ADD_FAILURE() << type << ": " << missing << " (add a sample to tests/components/samples_*.cpp that reaches it)";
  }
}

std::vector<std::string> AllTypes() {
  std::vector<std::string> types;
  for (const auto& [type, entry] : DefaultRegistry().entries()) types.push_back(type);
  return types;
}

INSTANTIATE_TEST_SUITE_P(AllComponents, JacobianTest, ::testing::ValuesIn(AllTypes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace hydromech
