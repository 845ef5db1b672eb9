#pragma once
// The ranks of an MPI job as the sweep's processes (docs/sweeps.md "MPI and Slurm"):
// `mpirun -n K hydromech sweep SPEC.json` or `srun hydromech sweep SPEC.json`. Built when
// CMake finds MPI (Debian: libopenmpi-dev); HYDROMECH_MPI is then defined.
//
// Dynamic scheduling without a idle master: rank 0 computes like every other rank, and a
// dispatcher thread of rank 0 answers the other ranks' requests for the next run from the
// same counter its own workers take from (polling with MPI_Test and a 1 ms sleep, so that it
// does not spin a core). A rank asks for one run at a time, so the runs go to whichever rank
// frees up first. Needs MPI_THREAD_MULTIPLE (Open MPI has it).
#include <memory>
#include <vector>

#include "solvers/sweep/runner.hpp"

namespace hydromech::solvers::sweep {

class MpiDistribution : public Distribution {
 public:
  /// MPI_Init_thread; throws std::runtime_error without MPI_THREAD_MULTIPLE.
  MpiDistribution(int* argc, char*** argv);
  ~MpiDistribution() override;  // MPI_Finalize
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::vector<int> Share(std::vector<int> pending) override;
  std::unique_ptr<Scheduler> MakeScheduler(long count) override;
  void Barrier() override;
  /// Ends every rank of the job (an error on one rank would leave the others waiting).
  [[noreturn]] void Abort(int code);

  /// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun with PMI).
  static bool Launched();

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace hydromech::solvers::sweep
