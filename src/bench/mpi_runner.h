// The MPI runner (`porca bench --mpi` under mpirun): rank 0 owns the plan's store and hands out
// jobs one at a time to the ranks that ask (trials differ 1000x in cost, so dynamic beats static
// slices); every rank builds the same plan from the same request, so a job travels as a few
// numbers and comes back as its trials.jsonl line. Results are those of any other runner, trial
// by trial. A killed rank aborts the job (MPI's default), but every finished trial is already in
// the store: --resume completes the run, under MPI or not. Built when CMake finds MPI
// (PORCA_MPI); without it, --mpi is an InputError that says how to get it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/plan.h"

namespace porca::bench {

/// Was this porca built with MPI?
bool mpi_supported();

/// MPI_Init / MPI_Finalize around a run when `enable` (an exception leaving the run aborts every
/// rank with exit status 2, so no rank waits forever for a master that gave up).
class MpiSession {
 public:
  explicit MpiSession(bool enable);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool enabled_ = false;
  int rank_ = 0, size_ = 1;
};

/// Rank 0's side.
class MpiMaster {
 public:
  explicit MpiMaster(const BenchPlan& plan);
  using Sink = std::function<void(const Job&, const std::string& line, const sim::TrialResult&)>;
  /// Runs one phase's jobs on the other ranks (matched: the matched parameters' values); each
  /// finished job goes to `sink` on this rank. Throws InputError when a job failed.
  void run(const std::vector<Job>& jobs, const MatchedValues& matched, const Sink& sink);
  /// Tells every worker to leave.
  void stop();

 private:
  const BenchPlan& plan_;
  int workers_ = 0;
  std::vector<int> waiting_;  ///< Workers that asked for the next phase's first job.
};

/// A worker rank's whole life: ask, run, answer, until rank 0 says stop.
void run_mpi_worker(const BenchPlan& plan);

}  // namespace porca::bench
