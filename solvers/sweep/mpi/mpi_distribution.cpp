#include "solvers/sweep/mpi/mpi_distribution.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace hydromech::solvers::sweep {

namespace {

constexpr int kAsk = 71, kGive = 72;

/// Rank 0: its own threads take runs from the counter; the dispatcher thread hands the
/// other ranks theirs from it until each has been told that none is left.
class DispatchingScheduler : public Scheduler {
 public:
  DispatchingScheduler(long count, int ranks) : count_(count), ranks_(ranks) {
    if (ranks_ > 1) dispatcher_ = std::thread([this] { Dispatch(); });
  }
  ~DispatchingScheduler() override {
    if (dispatcher_.joinable()) dispatcher_.join();
  }
  long Next() override { return Take(); }

 private:
  long Take() {
    const long k = next_.fetch_add(1);
    return k < count_ ? k : -1;
  }
  void Dispatch() {
    int finished = 0;
    while (finished < ranks_ - 1) {
      int ask = 0;
      MPI_Request request;
      MPI_Irecv(&ask, 1, MPI_INT, MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &request);
      MPI_Status status;
      for (int done = 0; MPI_Test(&request, &done, &status), !done;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      const long k = Take();
      MPI_Send(&k, 1, MPI_LONG, status.MPI_SOURCE, kGive, MPI_COMM_WORLD);
      if (k < 0) ++finished;
    }
  }
  const long count_;
  const int ranks_;
  std::atomic<long> next_{0};
  std::thread dispatcher_;
};

/// Every other rank: asks rank 0 for one run at a time (its threads one after another).
class AskingScheduler : public Scheduler {
 public:
  long Next() override {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return -1;
    const int ask = 1;
    long k = -1;
    MPI_Send(&ask, 1, MPI_INT, 0, kAsk, MPI_COMM_WORLD);
    MPI_Request request;
    MPI_Irecv(&k, 1, MPI_LONG, 0, kGive, MPI_COMM_WORLD, &request);
    for (int got = 0; MPI_Test(&request, &got, MPI_STATUS_IGNORE), !got;) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    done_ = k < 0;
    return k;
  }

 private:
  std::mutex mutex_;
  bool done_ = false;
};

}  // namespace

MpiDistribution::MpiDistribution(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_MULTIPLE) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not provide MPI_THREAD_MULTIPLE, which the sweep needs");
  }
}

MpiDistribution::~MpiDistribution() { MPI_Finalize(); }

std::vector<int> MpiDistribution::Share(std::vector<int> pending) {
  long n = static_cast<long>(pending.size());
  MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  pending.resize(static_cast<size_t>(n));
  if (n > 0) MPI_Bcast(pending.data(), static_cast<int>(n), MPI_INT, 0, MPI_COMM_WORLD);
  return pending;
}

std::unique_ptr<Scheduler> MpiDistribution::MakeScheduler(long count) {
  if (rank_ == 0) return std::make_unique<DispatchingScheduler>(count, size_);
  return std::make_unique<AskingScheduler>();
}

void MpiDistribution::Barrier() { MPI_Barrier(MPI_COMM_WORLD); }

void MpiDistribution::Abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

bool MpiDistribution::Launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALRANKID"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace hydromech::solvers::sweep
