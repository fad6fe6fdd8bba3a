#include "bench/mpi_runner.h"

#include <exception>
#include <stdexcept>

#include "core/input_error.h"

#ifdef PORCA_WITH_MPI
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#endif

namespace porca::bench {

#ifndef PORCA_WITH_MPI

bool mpi_supported() { return false; }

MpiSession::MpiSession(bool enable) {
  if (enable) {
    throw InputError("--mpi: this porca was built without MPI (install libopenmpi-dev and openmpi-bin, "
                     "then configure again: CMake finds MPI and builds the MPI runner)");
  }
}
MpiSession::~MpiSession() = default;
MpiMaster::MpiMaster(const BenchPlan& plan) : plan_(plan) {}
void MpiMaster::run(const std::vector<Job>&, const MatchedValues&, const Sink&) { throw std::logic_error("no MPI"); }
void MpiMaster::stop() {}
void run_mpi_worker(const BenchPlan&) { throw std::logic_error("no MPI"); }

#else

namespace {

constexpr int kJobTag = 1;
constexpr int kResultTag = 2;
// JobMessage.planner values that are not planners.
constexpr std::int64_t kPhaseEnd = -1;
constexpr std::int64_t kQuit = -2;
// The first byte of a worker's message.
constexpr char kResult = 'R';
constexpr char kError = 'E';
constexpr char kReady = 'Q';

struct JobMessage {
  std::int64_t scenario = 0;
  std::int64_t planner = 0;  ///< Index into the plan's planners, or kPhaseEnd / kQuit.
  std::int64_t trial = 0;
  double speed = 0.0;        ///< The matched Const-Speed speed for this scenario (0: none).
};

void send_job(int to, const JobMessage& m) {
  MPI_Send(&m, sizeof m, MPI_BYTE, to, kJobTag, MPI_COMM_WORLD);
}

/// Receives the next worker message: its source, kind and text.
std::pair<int, std::string> receive_from_worker() {
  MPI_Status status;
  MPI_Probe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return {status.MPI_SOURCE, text};
}

void send_to_master(char kind, const std::string& text) {
  std::string msg(1, kind);
  msg += text;
  MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
}

}  // namespace

bool mpi_supported() { return true; }

MpiSession::MpiSession(bool enable) : enabled_(enable) {
  if (!enabled_) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ < 2) {
    MPI_Finalize();
    enabled_ = false;
    throw InputError("--mpi: run it under mpirun with at least 2 ranks (rank 0 hands out the jobs), e.g. mpirun -n 3 porca bench --mpi ...");
  }
}

MpiSession::~MpiSession() {
  if (!enabled_) return;
  if (std::uncaught_exceptions() > 0) MPI_Abort(MPI_COMM_WORLD, 2);
  MPI_Finalize();
}

MpiMaster::MpiMaster(const BenchPlan& plan) : plan_(plan) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  workers_ = size - 1;
}

void MpiMaster::run(const std::vector<Job>& jobs, const MatchedValues& matched, const Sink& sink) {
  const auto& planners = plan_.planners();
  std::vector<Job> running(static_cast<std::size_t>(workers_) + 1);
  std::vector<char> parked(static_cast<std::size_t>(workers_) + 1, 0);
  int parked_count = 0;
  std::size_t next = 0;
  std::string error;
  // Answers a worker that asks: its next job, or the end of this phase.
  const auto serve = [&](int to) {
    JobMessage m;
    if (next < jobs.size() && error.empty()) {
      const Job& job = jobs[next++];
      running[static_cast<std::size_t>(to)] = job;
      m.scenario = static_cast<std::int64_t>(job.scenario);
      m.planner = std::find(planners.begin(), planners.end(), job.planner) - planners.begin();
      m.trial = job.trial;
      m.speed = plan_.matched_value(job, matched).value_or(0.0);
    } else {
      m.planner = kPhaseEnd;
      parked[static_cast<std::size_t>(to)] = 1;
      ++parked_count;
    }
    send_job(to, m);
  };
  for (const int w : waiting_) serve(w);  // they asked at the end of the last phase
  waiting_.clear();
  while (parked_count < workers_) {
    const auto [from, text] = receive_from_worker();
    const char kind = text.empty() ? kReady : text[0];
    if (kind == kReady && parked[static_cast<std::size_t>(from)]) {
      waiting_.push_back(from);  // done with this phase, asking for the next one
      continue;
    }
    if (kind == kResult) {
      const std::string line = text.substr(1);
      sink(running[static_cast<std::size_t>(from)], line, sim::TrialResult::from_json(nlohmann::json::parse(line)));
    } else if (kind == kError && error.empty()) {
      error = text.substr(1);
    }
    serve(from);
  }
  if (!error.empty()) throw InputError(error);
}

void MpiMaster::stop() {
  // Every worker asks again after a phase ends (some already have): answer with quit.
  JobMessage quit;
  quit.planner = kQuit;
  for (const int w : waiting_) send_job(w, quit);
  for (std::size_t k = waiting_.size(); k < static_cast<std::size_t>(workers_); ++k) {
    send_job(receive_from_worker().first, quit);
  }
  waiting_.clear();
}

void run_mpi_worker(const BenchPlan& plan) {
  send_to_master(kReady, "");
  while (true) {
    JobMessage m;
    MPI_Recv(&m, sizeof m, MPI_BYTE, 0, kJobTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (m.planner == kQuit) return;
    if (m.planner == kPhaseEnd) {
      send_to_master(kReady, "");
      continue;
    }
    const Job job{static_cast<std::size_t>(m.scenario), plan.planners()[static_cast<std::size_t>(m.planner)], m.trial};
    try {
      send_to_master(kResult, plan.run_job(job, m.speed > 0 ? std::optional(m.speed) : std::nullopt).first);
    } catch (const std::exception& e) {
      send_to_master(kError, plan.scenarios()[job.scenario]->name + "/" + job.planner + " trial " +
                                 std::to_string(job.trial) + ": " + e.what());
    }
  }
}

#endif

}  // namespace porca::bench
