// hydromech sweep SPEC.json [-o OUT.h5] [--jobs N] [--restart] [--check] [SIMULATION FLAGS]
// (docs/sweeps.md): the runs of a sweep spec on this machine's cores, or on the ranks of an
// MPI job (mpirun -n K hydromech sweep ..., srun hydromech sweep ...).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "components/register.hpp"
#include "core/errors.hpp"
#include "netlists/sweep_spec.hpp"
#include "solvers/cli/commands.hpp"
#include "solvers/cli/options.hpp"
#include "solvers/sweep/runner.hpp"
#ifdef HYDROMECH_MPI
#include "solvers/sweep/mpi/mpi_distribution.hpp"
#endif

namespace hydromech::cli {

namespace {

struct SweepArguments {
  std::string out;
  int jobs = 0;
  bool jobs_given = false, restart = false, quiet = false, check = false;
  SimulationFlags settings;
};

const CommandSpec<SweepArguments>& SweepSpec() {
  using A = SweepArguments;
  static const CommandSpec<A> spec{
      "sweep", "SPEC.json [options]",
      "the runs of a sweep spec (parameters sampled, scenarios, faults) in parallel -> OUT.h5 (table, traces) and "
      "OUT.csv (one row per run); resumable: the same command again skips the finished runs (docs/sweeps.md)",
      {{{"-o", "--out"}, "OUT.h5", "the HDF5 result (default SPEC's name .h5); the summary is OUT.csv, the journal OUT.h5.journal/",
        [](A& a, const std::string& v) { a.out = v; }},
       {{"-j", "--jobs"}, "N", "worker threads per process (default: the cores; 1 per MPI rank)",
        [](A& a, const std::string& v) {
          a.jobs = ParseJobs(v);
          a.jobs_given = true;
        }},
       {{"--restart"}, "", "discard the runs recorded by an earlier start of this sweep", [](A& a, const std::string&) { a.restart = true; }},
       {{"--check"}, "", "exit code 4 when a run failed or a metric is beyond its limits", [](A& a, const std::string&) { a.check = true; }},
       {{"-q", "--quiet"}, "", "no progress line", [](A& a, const std::string&) { a.quiet = true; }}},
      true,
      "MPI: mpirun -n K hydromech sweep SPEC.json (or srun under Slurm); rank 0 writes the files.\n"};
  return spec;
}

void PrintOutcome(const netlists::SweepSpec& spec, const solvers::sweep::SweepOutcome& o) {
  std::fprintf(stderr, "sweep %s: %d runs (%d earlier, %d now), %d failed, %d beyond a limit, %.2f s\n",
               spec.name.c_str(), o.runs, o.skipped, o.ran, o.failed, o.limits_failed, o.wall_seconds);
  for (const std::string& w : o.written) std::fprintf(stderr, "wrote %s\n", w.c_str());
}

int RunIn(solvers::sweep::Distribution& distribution, const netlists::SweepSpec& spec, const SweepArguments& a) {
  solvers::sweep::SweepOptions options;
  options.out = a.out.empty() ? std::filesystem::path(spec.path).stem().string() + ".h5" : a.out;
  options.jobs = a.jobs_given || distribution.size() == 1 ? a.jobs : 1;
  options.restart = a.restart;
  options.quiet = a.quiet;
  const SimulationFlags flags = a.settings;
  options.settings = [flags](const solvers::SimulationOptions& o) { return WithFlags(o, flags); };
  const solvers::sweep::SweepOutcome o = solvers::sweep::RunSweep(spec, options, DefaultRegistry(), distribution);
  if (distribution.rank() != 0) return 0;
  if (!a.quiet) PrintOutcome(spec, o);
  return a.check && (o.failed > 0 || o.limits_failed > 0) ? 4 : 0;
}

}  // namespace

int Sweep(const std::vector<std::string>& args) {
  SweepArguments a;
  std::vector<std::string> positionals;
  const CommandSpec<SweepArguments>& cmd = SweepSpec();
  if (!ParseCommand(cmd, args, a, positionals, &a.settings)) {
    std::fputs(CommandHelp(cmd).c_str(), stdout);
    return 0;
  }
  if (positionals.size() != 1) throw core::InputError("sweep: expected one SPEC.json (hydromech sweep --help)");
  const netlists::SweepSpec spec = netlists::LoadSweepSpec(positionals[0]);
  WithFlags(solvers::SimulationOptions{}, a.settings);  // a bad flag is bad input before any run
#ifdef HYDROMECH_MPI
  if (solvers::sweep::MpiDistribution::Launched()) {
    solvers::sweep::MpiDistribution mpi(nullptr, nullptr);
    if (mpi.size() > 1) {
      try {
        return RunIn(mpi, spec, a);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "error (rank %d): %s\n", mpi.rank(), e.what());
        mpi.Abort(dynamic_cast<const core::InputError*>(&e) != nullptr ? 2 : 1);
      }
    }
    return RunIn(mpi, spec, a);
  }
#endif
  solvers::sweep::Distribution local;
  return RunIn(local, spec, a);
}

}  // namespace hydromech::cli
