#include "benchmarks/stress/variations.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "solvers/transient.hpp"

namespace hydromech::stress {

namespace {

struct Range {
  double lo, hi;
};

/// Uniform numbers from std::mt19937_64 by bit arithmetic: the standard distributions
/// may differ between standard libraries, this does not.
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  double Uniform(Range r) { return r.lo + (r.hi - r.lo) * Unit(); }
  double LogUniform(Range r) { return std::exp(Uniform({std::log(r.lo), std::log(r.hi)})); }
  bool Chance(double p) { return Unit() < p; }
  int Integer(int lo, int hi) { return std::min(hi, lo + static_cast<int>(Unit() * (hi - lo + 1))); }

 private:
  double Unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  std::mt19937_64 rng_;
};

constexpr int kDigits = 5;  // significant digits of every drawn value (the command line's text)

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", kDigits, v);
  return buf;
}

/// The value exactly as the command line spells it, so in-process and shell runs agree.
double Rounded(double v) { return std::stod(Number(v)); }

void Set(Variation& v, const std::string& name, double value, const std::string& unit = "") {
  v.overrides.push_back({name, Number(value) + unit});
}
void SetText(Variation& v, const std::string& name, const std::string& json) { v.overrides.push_back({name, json}); }

// ---------------------------------------------------------------------------------
// "reduced": netlists/reduced_brake_system.json over the ranges of issue 9 ("Why").
constexpr const char* kReducedNetlist = "netlists/reduced_brake_system.json";
constexpr Range kSupplyBar{80.0, 210.0};
constexpr Range kAirPercent{0.0, 5.0};
constexpr Range kVolumeL{0.5, 30.0};
constexpr Range kShoeMassKg{10.0, 150.0};
constexpr Range kSpoolOmega{60.0, 600.0};  // rad/s
constexpr Range kSpoolZeta{0.3, 1.2};
constexpr Range kOverlapX0{0.002, 0.03};
constexpr Range kCurrentOffset{-0.04, 0.04};
constexpr int kMaxSteps = 6;
constexpr Range kCurrentLevel{-1.0, 1.0};
constexpr Range kStepGapS{0.1, 2.5};  // between two current steps
constexpr double kSettleS = 2.0;      // t_end after the last step
constexpr double kLinearChance = 0.5;  // u.interpolation linear, else hold
constexpr Range kWideRtol{1e-8, 1e-4};  // log-uniform

/// [[0, u0], [t1, u1], ...]: the level at t = 0 and one to six steps; returns the last step's time.
double DrawCurrentTable(Sampler& s, Variation& v) {
  const int steps = s.Integer(1, kMaxSteps);
  std::string table = "[[0," + Number(s.Uniform(kCurrentLevel)) + "]";
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    t = Rounded(t + s.Uniform(kStepGapS));
    table += ",[" + Number(t) + "," + Number(s.Uniform(kCurrentLevel)) + "]";
  }
  SetText(v, "u.points", table + "]");
  SetText(v, "u.interpolation", s.Chance(kLinearChance) ? "\"linear\"" : "\"hold\"");
  return t;
}

Variation DrawReduced(Sampler& s) {
  Variation v;
  v.netlist = kReducedNetlist;
  Set(v, "PS", s.Uniform(kSupplyBar), "bar");
  Set(v, "R", s.Uniform(kAirPercent), "%");
  Set(v, "V0", s.Uniform(kVolumeL), "L");
  Set(v, "m", s.Uniform(kShoeMassKg), "kg");
  Set(v, "omega0", s.Uniform(kSpoolOmega), "rad/s");
  Set(v, "zeta", s.Uniform(kSpoolZeta));
  Set(v, "x0", s.Uniform(kOverlapX0));
  Set(v, "u0", s.Uniform(kCurrentOffset));
  const double last_step = DrawCurrentTable(s, v);
  v.solver.t_end = Rounded(last_step + kSettleS);
  v.solver.rtol = Rounded(s.LogUniform(kWideRtol));
  return v;
}

// ---------------------------------------------------------------------------------
// "estop": the brake channel's emergency stop (examples/brake_channel_estop.json,
// parameters of netlists/brake_channel.json, docs/brake-channel.md), ranges of issue 9.
constexpr const char* kEstopNetlist = "examples/brake_channel_estop.json";
constexpr const char* kEstopPipeNetlist = "examples/brake_channel_estop_pipe.json";
constexpr Range kPumpFlowLpm{6.0, 30.0};
constexpr Range kPumpPressureBar{125.0, 180.0};
constexpr double kPumpBandBar = 5.0;  // band_pump of the netlist
// The safety relief (180 bar at the netlist's 145 bar compensator) must stay above the
// compensator, or the pump would deliver into it at rest: it keeps the netlist's 35 bar margin.
constexpr double kSafetyMarginBar = 35.0;
constexpr Range kAccumulatorL{1.0, 10.0};
constexpr Range kPreChargeBar{60.0, 110.0};  // always below the supply's 125 bar minimum
// p9 < p10 always holds (they meet only at 80 bar), both below p_rel and valve 10
// below the ~107 bar at which the linings touch, as the circuit requires.
constexpr Range kRelief9Bar{30.0, 80.0};
constexpr Range kRelief10Bar{80.0, 105.0};
constexpr double kPrimeOffChance = 0.25;
constexpr Range kPrimeS{0.1, 0.4};
constexpr Range kSwitchS{0.010, 0.080};
constexpr Range kSealFrictionN{0.0, 500.0};
constexpr Range kChannelAirPercent{0.0, 3.0};
constexpr Range kChannelVolumeL{1.0, 15.0};
constexpr Range kReleaseBar{110.0, 122.0};
constexpr Range kGainFactor{0.5, 3.0};  // log-uniform on kp and ki
constexpr double kKp = 1e-7, kKi = 5e-8;  // the netlist's PI gains
constexpr double kTightRtolChance = 0.5;  // rtol 1e-6, else 1e-4
// The e-stop at any time after the release to p_rel has begun at 0.5 s (also while the
// pistons still travel); the run goes on as long after it as the example's (5 s -> 11 s).
constexpr Range kEstopS{1.0, 6.0};
constexpr double kAfterEstopS = 6.0;
constexpr double kNoPipeChance = 0.2;  // pipe length 0: the netlist without a pipe
constexpr Range kPipeM{0.0, 60.0};
constexpr double kPipeSegmentM = 2.0;  // the example's 40 m in 20 segments

void DrawPipe(Sampler& s, Variation& v) {
  if (s.Chance(kNoPipeChance)) {
    v.netlist = kEstopNetlist;
    return;
  }
  v.netlist = kEstopPipeNetlist;
  double length = 0.0;
  while (!(length > 0.0)) length = Rounded(s.Uniform(kPipeM));
  Set(v, "L_pipe", length, "m");
  Set(v, "N_pipe", std::max(1.0, std::round(length / kPipeSegmentM)));
}

Variation DrawEstop(Sampler& s) {
  Variation v;
  DrawPipe(s, v);
  Set(v, "q_pump", s.Uniform(kPumpFlowLpm), "l/min");
  // The servo valve can hold p_rel only if the compensator delivers full flow above it.
  const double p_rel = s.Uniform(kReleaseBar);
  const double p_pump = s.Uniform({std::max(kPumpPressureBar.lo, p_rel + kPumpBandBar), kPumpPressureBar.hi});
  Set(v, "p_rel", p_rel, "bar");
  Set(v, "p_pump", p_pump, "bar");
  Set(v, "p_safety", p_pump + kSafetyMarginBar, "bar");
  Set(v, "V_acc", s.Uniform(kAccumulatorL), "L");
  Set(v, "p_pre", s.Uniform(kPreChargeBar), "bar");
  Set(v, "p9", s.Uniform(kRelief9Bar), "bar");
  Set(v, "p10", s.Uniform(kRelief10Bar), "bar");
  const bool prime = !s.Chance(kPrimeOffChance);
  Set(v, "prime", prime ? 1.0 : 0.0);
  if (prime) Set(v, "t_prime", s.Uniform(kPrimeS), "s");
  Set(v, "t_switch", 1e3 * s.Uniform(kSwitchS), "ms");
  Set(v, "Ff_seal", s.Uniform(kSealFrictionN), "N");
  Set(v, "R", s.Uniform(kChannelAirPercent), "%");
  Set(v, "V0", s.Uniform(kChannelVolumeL), "L");
  Set(v, "kp", kKp * s.LogUniform(kGainFactor));
  Set(v, "ki", kKi * s.LogUniform(kGainFactor));
  const double t_estop = Rounded(s.Uniform(kEstopS));
  Set(v, "t_estop", t_estop, "s");
  v.solver.t_end = Rounded(t_estop + kAfterEstopS);
  v.solver.rtol = s.Chance(kTightRtolChance) ? 1e-6 : 1e-4;
  return v;
}

// ---------------------------------------------------------------------------------
// "full_caliper": the static characteristic with the complete caliper of thesis 3.4.1
// (benchmarks/stress/full_caliper_characteristic.json on netlists/library/caliper_half_full.json).
// The ramp's amplitude, the masses, the stiffnesses and the backlash +-50 % about the
// file's defaults; to follow a change of that file, edit the two tables below.
constexpr const char* kFullCaliperNetlist = "benchmarks/stress/full_caliper_characteristic.json";
constexpr const char* kFullCaliperSubcircuit = "netlists/library/caliper_half_full.json";
constexpr Range kRelative{0.5, 1.5};

struct RelativeParameter {
  const char* name;  // a netlist parameter, or stand.<subcircuit parameter>
  double nominal;    // in `unit`
  const char* unit;
};
constexpr RelativeParameter kFullCaliperVaried[] = {
    {"p_max", 145.0, "bar"},          // the ramp's top (from p_min = 20 bar and back)
    {"m", 43.0, "kg"},                // moving mass m1 + m2 + m3 + m4
    {"stand.m5", 50.0, "kg"},         // yoke half
    {"K", 10.0, "GN/m"},              // k3, the rear stop
    {"stand.k_plate", 5.0, "GN/m"},   // k4, screws I
    {"stand.k_screw", 5.0, "GN/m"},   // k5, k6, screw head faces
    {"stand.k_thread", 5.0, "GN/m"},  // k7, k8, thread flanks
    {"stand.k_yoke", 2.0, "GN/m"},    // k9, yoke bending
    {"stand.b_screw", 0.10, "mm"},    // backlash d + e
    {"stand.b_thread", 0.10, "mm"},   // backlash f + g
};
/// m2, m3, m4 as fractions of the drawn m (each fraction +-50 %; m1 = m - m2 - m3 - m4 > 0.4 m).
struct MassFraction {
  const char* name;
  double fraction;
};
constexpr MassFraction kFullCaliperMassFractions[] = {{"stand.m2", 0.19}, {"stand.m3", 0.09}, {"stand.m4", 0.02}};

Variation DrawFullCaliper(Sampler& s) {
  Variation v;
  v.netlist = kFullCaliperNetlist;
  double m = 0.0;
  for (const RelativeParameter& p : kFullCaliperVaried) {
    const double value = Rounded(p.nominal * s.Uniform(kRelative));
    if (std::string(p.name) == "m") m = value;
    Set(v, p.name, value, p.unit);
  }
  for (const MassFraction& f : kFullCaliperMassFractions) Set(v, f.name, m * f.fraction * s.Uniform(kRelative), "kg");
  // t_end stays the netlist's: the whole ramp up and down.
  v.solver.rtol = Rounded(s.LogUniform(kWideRtol));
  return v;
}

// ---------------------------------------------------------------------------------

struct Scenario {
  std::string name;
  std::function<Variation(Sampler&)> draw;
  std::string required_file;  // relative to the source tree; empty: always available
};

const std::vector<Scenario>& Scenarios() {
  static const std::vector<Scenario> kScenarios{
      {"reduced", DrawReduced, ""},
      {"estop", DrawEstop, ""},
      {"full_caliper", DrawFullCaliper, kFullCaliperSubcircuit},
  };
  return kScenarios;
}

const Scenario& Find(const std::string& name) {
  for (const Scenario& s : Scenarios()) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("unknown scenario '" + name + "' (reduced, estop, full_caliper)");
}

/// Thrown from the progress callback when a run exceeds its wall-clock limit; not a
/// std::exception, so that no handler inside the solver mistakes it for its own.
struct WallLimitExceeded {
  double t;
};

/// The netlist's options with the variation's, as `hydromech run --t-end --rtol --atol --no-reduce`
/// would set them (the reproducer command the report prints).
solvers::SimulationOptions OptionsOf(solvers::SimulationOptions o, const SolverSettings& run) {
  if (run.t_end > 0.0) o.t_end = run.t_end;
  o.rtol = run.rtol;
  o.atol = run.atol.value_or(o.atol);
  if (run.no_reduce) o.reduce = false;
  return o;
}

void Simulate(const Variation& v, const RunOptions& options, const std::chrono::steady_clock::time_point start,
              long& steps) {
  const std::string path = (std::filesystem::path(options.source_dir) / v.netlist).string();
  const netlists::LoadedNetlist net = netlists::LoadNetlistFile(path, v.overrides, DefaultRegistry());
  const solvers::SimulationOptions opt = OptionsOf(net.simulation, v.solver);
  const auto progress = [&](double t) {
    ++steps;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall > options.wall_limit_seconds) throw WallLimitExceeded{t};
  };
  solvers::Simulate(*net.network, opt, [](double, const double*, const double*, const core::Discrete&) {}, progress);
}

bool NeedsQuotes(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    return !(std::isalnum(static_cast<unsigned char>(c)) || std::string("._-+=/%:").find(c) != std::string::npos);
  });
}

std::string Quoted(const std::string& s) { return NeedsQuotes(s) ? "'" + s + "'" : s; }

}  // namespace

const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n;
    for (const Scenario& s : Scenarios()) n.push_back(s.name);
    return n;
  }();
  return kNames;
}

std::string Unavailable(const std::string& scenario, const std::string& source_dir) {
  const Scenario& s = Find(scenario);
  if (s.required_file.empty() || std::filesystem::exists(std::filesystem::path(source_dir) / s.required_file)) {
    return "";
  }
  return "not available: " + s.required_file + " does not exist";
}

Variation DrawVariation(const std::string& scenario, std::uint64_t seed) {
  Sampler sampler(seed);
  Variation v = Find(scenario).draw(sampler);
  v.scenario = scenario;
  v.seed = seed;
  return v;
}

RunResult RunVariation(const Variation& variation, const RunOptions& options) {
  RunResult r;
  r.command = CommandLine(variation);
  const auto start = std::chrono::steady_clock::now();
  try {
    Simulate(variation, options, start, r.steps);
    r.ok = true;
    r.kind = ExitKind::kOk;
  } catch (const core::InputError& e) {
    r.kind = ExitKind::kInputError;
    r.message = e.what();
  } catch (const core::SolverError& e) {
    r.kind = ExitKind::kSolverError;
    r.message = e.what();
  } catch (const WallLimitExceeded& e) {
    r.kind = ExitKind::kTimeout;
    r.message = "wall-clock limit of " + Number(options.wall_limit_seconds) + " s exceeded at t = " + Number(e.t) +
                " s after " + std::to_string(r.steps) + " steps";
  } catch (const std::exception& e) {
    r.kind = ExitKind::kInternalError;
    r.message = std::string("internal exception: ") + e.what();
  } catch (...) {
    r.kind = ExitKind::kInternalError;
    r.message = "internal exception of unknown type";
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string CommandLine(const Variation& v) {
  std::string cmd = "hydromech run " + v.netlist;
  for (const netlists::Override& o : v.overrides) cmd += " --set " + Quoted(o.name + "=" + o.value);
  if (v.solver.t_end > 0.0) cmd += " --t-end " + Number(v.solver.t_end);
  cmd += " --rtol " + Number(v.solver.rtol);
  if (v.solver.atol) cmd += " --atol " + Number(*v.solver.atol);
  if (v.solver.no_reduce) cmd += " --no-reduce";
  return cmd;
}

const char* ExitKindName(ExitKind kind) {
  switch (kind) {
    case ExitKind::kOk:
      return "ok";
    case ExitKind::kInputError:
      return "input error";
    case ExitKind::kSolverError:
      return "solver error";
    case ExitKind::kTimeout:
      return "timeout";
    case ExitKind::kInternalError:
      return "internal exception";
  }
  return "?";
}

}  // namespace hydromech::stress
