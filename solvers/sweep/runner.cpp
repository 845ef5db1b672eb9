#include "solvers/sweep/runner.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/errors.hpp"
#include "netlists/result_columns.hpp"
#include "solvers/modal_metrics.hpp"
#include "solvers/report.hpp"
#include "solvers/results/result_writer.hpp"
#include "solvers/sweep/sweep_files.hpp"
#include "solvers/transient.hpp"

namespace hydromech::solvers::sweep {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class LocalScheduler : public Scheduler {
 public:
  explicit LocalScheduler(long count) : count_(count) {}
  long Next() override {
    const long k = next_.fetch_add(1);
    return k < count_ ? k : -1;
  }

 private:
  const long count_;
  std::atomic<long> next_{0};
};

/// Thrown from the progress callback when a run is over its wall-time limit.
struct OverWallLimit {};

/// The run's output columns at every output time: the netlist's outputs (for the metrics)
/// and, when traces are kept, the spec's selection, every n-th row and the last.
class Recorder {
 public:
  Recorder(const netlists::LoadedNetlist& net, const netlists::SweepSpec& spec)
      : net_(net), metric_cols_(netlists::SelectColumns(net, "")), every_(spec.every) {
    Init(metrics_, metric_cols_);
    if (spec.traces != netlists::TraceKeep::kNone) {
      trace_is_metrics_ = spec.outputs.empty();  // the netlist's outputs: the values are the metrics' row
      trace_cols_ = trace_is_metrics_ ? metric_cols_ : netlists::SelectColumns(net, spec.outputs);
      Init(trace_, trace_cols_);
      keep_trace_ = true;
    }
    if (spec.traces == netlists::TraceKeep::kFull) every_ = 1;
    last_row_.resize(trace_cols_.probes.size());
  }
  void operator()(double t, const double* y, const double* yp, const core::Discrete& d) {
    metrics_.t.push_back(t);
    for (size_t k = 0; k < metric_cols_.probes.size(); ++k) {
      metrics_.columns[k].push_back(Value(metric_cols_, k, t, y, yp, d));
    }
    if (!keep_trace_) return;
    for (size_t k = 0; k < last_row_.size(); ++k) {
      last_row_[k] = trace_is_metrics_ ? metrics_.columns[k].back() : Value(trace_cols_, k, t, y, yp, d);
    }
    last_t_ = t;
    if (rows_++ % every_ == 0) AppendLast();
  }
  const Series& metrics() const { return metrics_; }
  bool keeps_trace() const { return keep_trace_; }
  /// The trace, with the last output row (a decimated trace ends where the run ended).
  const Series& trace() {
    if (rows_ > 0 && trace_.t.back() < last_t_) AppendLast();
    return trace_;
  }

 private:
  static void Init(Series& s, const netlists::ResultColumns& c) {
    s.names = c.names;
    s.units = c.units;
    s.columns.assign(c.names.size(), {});
  }
  double Value(const netlists::ResultColumns& c, size_t k, double t, const double* y, const double* yp,
               const core::Discrete& d) const {
    return c.scales[k] * net_.network->Evaluate(c.probes[k], t, y, yp, &d);
  }
  void AppendLast() {
    trace_.t.push_back(last_t_);
    for (size_t k = 0; k < last_row_.size(); ++k) trace_.columns[k].push_back(last_row_[k]);
  }
  const netlists::LoadedNetlist& net_;
  netlists::ResultColumns metric_cols_, trace_cols_;
  Series metrics_, trace_;
  bool keep_trace_ = false, trace_is_metrics_ = false;
  int every_ = 1;
  long rows_ = 0;
  double last_t_ = 0.0;
  std::vector<double> last_row_;
};

std::string RunSource(const netlists::SweepSpec& spec, const netlists::SweepRun& run) {
  std::string s = spec.path + ": run " + std::to_string(run.id) + " (" + spec.scenarios[run.scenario].name;
  if (run.fault >= 0) s += ", fault " + spec.faults[run.fault].name;
  return s + ")";
}

SimulationOptions OptionsOf(const netlists::LoadedNetlist& net, const SweepOptions& options) {
  return options.settings ? options.settings(net.simulation) : net.simulation;
}

void FillMetrics(const std::vector<MetricResult>& results, RunRecord& r) {
  for (const MetricResult& m : results) {
    const bool limited = !std::isnan(m.min) || !std::isnan(m.max);  // "" for a figure without limits
    const std::string status = limited ? StatusName(m.status) : "";
    r.metrics.push_back({m.name, m.unit, status, m.display});  // NaN when undefined
  }
  r.limits_met = AllLimitsMet(results);
}

/// The simulation and the metrics of a loaded run.
void Simulate(const netlists::LoadedNetlist& net, const netlists::SweepSpec& spec, const SweepOptions& options,
              const Journal* traces, RunRecord& r) {
  const SimulationOptions opt = OptionsOf(net, options);
  Recorder rec(net, spec);
  RunStates states(ResonanceTimes(net.metrics, net.parameters, opt.t0, opt.t_end));  // for "resonance"
  const Clock::time_point start = Clock::now();
  const double limit = spec.run_wall_limit;
  const auto progress = [&](double) {
    if (std::chrono::duration<double>(Clock::now() - start).count() > limit) throw OverWallLimit{};
  };
  const SolverStats stats = solvers::Simulate(
      *net.network, opt,
      [&](double t, const double* y, const double* yp, const core::Discrete& d) {
        rec(t, y, yp, d);
        states.Offer(t, y, yp, net.network->size());
      },
      limit > 0.0 ? ProgressFn(progress) : nullptr);
  for (const StatField& f : StatFields(stats)) r.stats.emplace_back(f.name, f.value);
  FillMetrics(EvaluateMetrics(net.metrics, rec.metrics(), net.parameters, PolesAtFn(*net.network, opt, &states)), r);
  if (rec.keeps_trace() && traces != nullptr) {
    traces->WriteTrace(r.id, rec.trace());
    r.trace = true;
  }
  r.status = "ok";
}

/// The progress line on stderr: runs done of the plan, failures, elapsed time and the ETA
/// (redrawn on a terminal, else a line per 10 % or 30 s).
class Progress {
 public:
  Progress(int total, int earlier, bool show) : total_(total), earlier_(earlier), show_(show), tty_(::isatty(2)) {}
  void Done(const RunRecord& r) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (r.status != "ok") ++failed_;
    if (!show_) return;
    const double s = Seconds();
    const bool step = 10 * done_ / std::max(1, total_) != 10 * (done_ - 1) / std::max(1, total_);
    if (tty_ ? s - shown_ < 0.2 && done_ < total_ : !step && s - shown_ < 30.0) return;
    shown_ = s;
    const double eta = done_ > 0 ? s / done_ * (total_ - done_) : 0.0;
    std::fprintf(stderr, "%ssweep: %d/%d runs%s, %d failed, %.0f s, ETA %.0f s%s", tty_ ? "\r\033[K" : "",
                 done_ + earlier_, total_ + earlier_, earlier_ > 0 ? (" (" + std::to_string(earlier_) + " earlier)").c_str() : "",
                 failed_, s, eta, tty_ ? "" : "\n");
  }
  void Finish() {
    if (show_ && tty_ && done_ > 0) std::fprintf(stderr, "\n");
  }
  int done() const { return done_; }

 private:
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  const int total_, earlier_;
  const bool show_, tty_;
  int done_ = 0, failed_ = 0;
  double shown_ = -1.0;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
};

/// Every run's parameter values [sample][parameter] (SI); one empty sample without parameters.
std::vector<std::vector<double>> Samples(const netlists::SweepSpec& spec) {
  if (spec.parameters.empty()) return {{}};
  std::vector<Axis> axes;
  for (const netlists::SweepParameter& p : spec.parameters) axes.push_back(p.axis);
  try {
    return Sample(axes, spec.design);
  } catch (const std::invalid_argument& e) {
    throw core::InputError(spec.path + ": " + e.what());
  }
}

/// What a resumed sweep must match: the spec and its scenarios' netlists.
std::string SpecFingerprint(const netlists::SweepSpec& spec) {
  std::vector<std::string> texts{spec.text};
  for (const netlists::SweepScenario& sc : spec.scenarios) {
    texts.push_back(sc.netlist + "\n" + netlists::ReadFile(sc.netlist, "scenario " + sc.name));
  }
  return Fingerprint(texts);
}

struct Work {
  const netlists::SweepSpec& spec;
  const std::vector<netlists::SweepRun>& plan;
  const std::vector<std::vector<double>>& samples;
  const std::vector<int>& pending;
  const SweepOptions& options;
  const core::Registry& registry;
  Journal& journal;
  Progress& progress;
};

/// The worker threads of this process, each taking the next run from the scheduler; the
/// first error of the journal (a full disk) stops them and is rethrown.
void RunWorkers(const Work& w, Scheduler& scheduler) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = w.options.jobs > 0 ? w.options.jobs : static_cast<int>(cores);
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    try {
      for (long k = 0; !stop && (k = scheduler.Next()) >= 0;) {
        const netlists::SweepRun& run = w.plan[static_cast<size_t>(w.pending[static_cast<size_t>(k)])];
        const RunRecord r = RunOne(w.spec, run, w.samples[static_cast<size_t>(run.sample)], w.options, w.registry, &w.journal);
        w.journal.Append(r);
        w.progress.Done(r);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < jobs; ++i) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::unique_ptr<Scheduler> Distribution::MakeScheduler(long count) { return std::make_unique<LocalScheduler>(count); }

std::string JournalDir(const std::string& out) { return out + ".journal"; }

std::string SummaryCsvPath(const std::string& out) { return fs::path(out).replace_extension(".csv").string(); }

RunRecord RunOne(const netlists::SweepSpec& spec, const netlists::SweepRun& run, const std::vector<double>& sample,
                 const SweepOptions& options, const core::Registry& registry, const Journal* traces) {
  RunRecord r;
  r.id = run.id;
  const Clock::time_point start = Clock::now();
  try {
    const netlists::LoadedNetlist net = netlists::LoadNetlistText(
        netlists::RunNetlistText(spec, run), RunSource(spec, run), netlists::RunOverrides(spec, run, sample), registry,
        spec.dir);
    Simulate(net, spec, options, traces, r);
  } catch (const OverWallLimit&) {
    r.status = "timeout";
    r.message = "over the run's wall-time limit of " + std::to_string(spec.run_wall_limit) + " s";
  } catch (const core::SolverError& e) {
    r.status = "solver_failure";
    r.message = e.what();
  } catch (const core::InputError& e) {
    r.status = "input_error";
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = "internal_error";
    r.message = e.what();
  }
  if (r.status != "ok") {
    r.metrics.clear();
    r.stats.clear();
    r.trace = false;
    r.stats.emplace_back("wall_seconds", std::chrono::duration<double>(Clock::now() - start).count());
  }
  return r;
}

void CheckSweep(const netlists::SweepSpec& spec, const std::vector<double>& first_sample, const SweepOptions& options,
                const core::Registry& registry) {
  for (const netlists::SweepRun& run : netlists::PlanRuns(spec, 1)) {
    try {
      const netlists::LoadedNetlist net = netlists::LoadNetlistText(
          netlists::RunNetlistText(spec, run), RunSource(spec, run),
          netlists::RunOverrides(spec, run, first_sample), registry, spec.dir);
      const SimulationOptions opt = OptionsOf(net, options);
      const netlists::ResultColumns metric_cols = netlists::SelectColumns(net, "");
      CheckMetrics(net.metrics, metric_cols.names, net.parameters, opt.t0, opt.t_end);
      if (spec.traces != netlists::TraceKeep::kNone) netlists::SelectColumns(net, spec.outputs);
    } catch (const core::InputError& e) {
      std::string where = "scenario " + spec.scenarios[run.scenario].name;
      if (run.fault >= 0) where += ", fault " + spec.faults[run.fault].name;
      throw core::InputError(spec.path + ": " + where + ": " + e.what());
    }
  }
}

}  // namespace hydromech::solvers::sweep

namespace hydromech::solvers::sweep {

SweepOutcome RunSweep(const netlists::SweepSpec& spec, const SweepOptions& options, const core::Registry& registry,
                      Distribution& distribution) {
  if (ResultFormatOf(options.out, "-o") != ResultFormat::kHdf5) {
    throw core::InputError("-o: a sweep writes HDF5 (OUT.h5; the summary goes to OUT.csv), got " + options.out);
  }
  const Clock::time_point start = Clock::now();
  const std::vector<std::vector<double>> samples = Samples(spec);
  const std::vector<netlists::SweepRun> plan = netlists::PlanRuns(spec, static_cast<int>(samples.size()));
  CheckSweep(spec, samples.front(), options, registry);
  const std::string fingerprint = SpecFingerprint(spec);
  const bool root = distribution.rank() == 0;
  std::unique_ptr<Journal> journal;
  if (root) journal = std::make_unique<Journal>(JournalDir(options.out), fingerprint, options.restart, 0);
  distribution.Barrier();  // rank 0 has emptied a journal to restart before the others add their parts
  if (!root) journal = std::make_unique<Journal>(JournalDir(options.out), fingerprint, false, distribution.rank());
  SweepOutcome outcome;
  outcome.runs = static_cast<int>(plan.size());
  std::vector<int> pending;
  if (root) {
    const std::map<int, RunRecord> done = journal->ReadAll();
    for (const netlists::SweepRun& run : plan) {
      if (done.count(run.id) == 0) pending.push_back(run.id);
    }
  }
  pending = distribution.Share(std::move(pending));
  outcome.skipped = outcome.runs - static_cast<int>(pending.size());
  Progress progress(static_cast<int>(pending.size()), outcome.skipped, root && !options.quiet);
  const std::unique_ptr<Scheduler> scheduler = distribution.MakeScheduler(static_cast<long>(pending.size()));
  RunWorkers(Work{spec, plan, samples, pending, options, registry, *journal, progress}, *scheduler);
  progress.Finish();
  outcome.ran = progress.done();
  distribution.Barrier();
  if (root) {
    const std::map<int, RunRecord> records = journal->ReadAll();
    if (records.size() < plan.size()) {
      throw std::runtime_error(std::to_string(plan.size() - records.size()) +
                               " runs are not in the journal (a rank lost?): start the sweep again to finish them");
    }
    for (const auto& [id, r] : records) {
      if (r.status != "ok") ++outcome.failed;
      else if (!r.limits_met) ++outcome.limits_failed;
    }
    outcome.written = WriteSweepFiles(options.out, MakeSweepTable(spec, plan, samples, records), *journal);
  }
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

}  // namespace hydromech::solvers::sweep
