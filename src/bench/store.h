// The benchmark's store: one output directory, locked for the run (bench/directory_lock.h),
// holding manifest.json and the resumable trials.jsonl (one line per finished trial, appended and
// flushed as it finishes). Opening it for a resume checks that the manifest was written for the
// same plan and keeps every complete line; a line cut by a kill is dropped (that trial runs
// again). Thread-safe appends: the local runner's threads and the MPI master both write here.
#pragma once

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/directory_lock.h"
#include "sim/trial.h"

namespace porca::bench {

/// One trials.jsonl line as a record: its JSON and its result, or nothing when the line is not a
/// whole trial record (a line cut by a kill or a full disk). Never throws.
std::optional<std::pair<nlohmann::json, sim::TrialResult>> read_trial_record(const std::string& line);

class TrialStore {
 public:
  /// Checks that a kept record belongs to the plan (BenchPlan::check_record); throws InputError.
  using RecordCheck = std::function<void(const nlohmann::json& record, const sim::TrialResult& r, const std::string& where)>;

  /// Opens (creating) `dir` for a plan with `config`; with `resume`, the manifest must be the
  /// same plan's and finished trials are kept, each checked by `check`. Throws InputError naming
  /// `flag` and the problem.
  TrialStore(const std::string& dir, const nlohmann::json& config, bool resume, const std::string& flag = "--out",
             const RecordCheck& check = {});
  ~TrialStore();
  TrialStore(const TrialStore&) = delete;
  TrialStore& operator=(const TrialStore&) = delete;

  const sim::TrialResult* find(const std::string& scenario, const std::string& planner, long long trial) const;
  std::size_t size() const { return done_.size(); }
  /// Appends one trials.jsonl line (flushed) and keeps its result. A write that fails (a full
  /// disk) throws InputError naming the file and the OS error, keeps nothing, and makes every
  /// later add() throw too: the run stops with what is on disk, which --resume continues.
  void add(const std::string& line, const std::string& scenario, const std::string& planner, long long trial,
           const sim::TrialResult& r);
  /// Writes manifest.json atomically.
  void write_manifest(const nlohmann::json& manifest) const;
  /// Writes a file of the directory atomically.
  void write(const std::string& name, const std::string& content) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::unique_ptr<DirectoryLock> lock_;
  std::map<std::tuple<std::string, std::string, long long>, sim::TrialResult> done_;
  std::FILE* out_ = nullptr;
  std::string trials_path_;
  std::string failure_;  ///< Set by the first failed append.
  mutable std::mutex mutex_;
};

}  // namespace porca::bench
