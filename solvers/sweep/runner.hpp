#pragma once
// `hydromech sweep` (docs/sweeps.md): the runs of a spec handed out one at a time to worker
// threads, and across the ranks of an MPI job, as workers free up; each run loaded,
// simulated and reduced to its metrics on its own network; every finished run recorded in
// the journal (resumable), then the HDF5 file and the summary CSV written from the journal.
// A failed run is recorded with its status and message; it never stops the sweep.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "netlists/sweep_spec.hpp"
#include "solvers/simulation_options.hpp"
#include "solvers/sweep/journal.hpp"

namespace hydromech::solvers::sweep {

/// Hands out the indices 0..count-1 of the runs still to do, each once; -1 when none is left.
class Scheduler {
 public:
  virtual ~Scheduler() = default;
  virtual long Next() = 0;
};

/// The processes of the sweep: one (the default), or the ranks of an MPI job
/// (solvers/sweep/mpi_distribution.hpp).
class Distribution {
 public:
  virtual ~Distribution() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  /// The runs to do, as rank 0 read them from the journal, on every rank.
  virtual std::vector<int> Share(std::vector<int> pending) { return pending; }
  /// A scheduler shared by every thread of every rank.
  virtual std::unique_ptr<Scheduler> MakeScheduler(long count);
  /// Returns when every rank has called it.
  virtual void Barrier() {}
};

struct SweepOptions {
  std::string out;      // the HDF5 file; the summary is OUT with .csv, the journal OUT.journal/
  int jobs = 0;         // worker threads per process (0: the machine's cores)
  bool restart = false; // discard the journal's runs first
  bool quiet = false;   // no progress line
  /// The command line's simulation flags over a run's options (identity when none).
  std::function<SimulationOptions(const SimulationOptions&)> settings;
};

struct SweepOutcome {
  int runs = 0;      // in the plan
  int skipped = 0;   // finished before (the journal)
  int ran = 0;       // by this process now
  int failed = 0;    // of all runs: a status other than ok
  int limits_failed = 0;  // ok runs with a metric beyond its limits
  double wall_seconds = 0.0;
  std::vector<std::string> written;  // rank 0: the files
};

/// Everything of one run: the netlist loaded, simulated, its metrics; a kept trace is
/// written into the journal. Never throws for a failure of the run itself.
RunRecord RunOne(const netlists::SweepSpec& spec, const netlists::SweepRun& run, const std::vector<double>& sample,
                 const SweepOptions& options, const core::Registry& registry, const Journal* traces);

/// Loads every scenario and fault once (with the first sample) and checks the metrics and
/// trace outputs, so that a mistake in the spec is bad input before any run.
void CheckSweep(const netlists::SweepSpec& spec, const std::vector<double>& first_sample, const SweepOptions& options,
                const core::Registry& registry);

/// The whole sweep. Throws core::InputError for a bad spec or options.
SweepOutcome RunSweep(const netlists::SweepSpec& spec, const SweepOptions& options, const core::Registry& registry,
                      Distribution& distribution);

/// The journal folder and the summary CSV of an output file (OUT.h5 -> OUT.h5.journal, OUT.csv).
std::string JournalDir(const std::string& out);
std::string SummaryCsvPath(const std::string& out);

}  // namespace hydromech::solvers::sweep
