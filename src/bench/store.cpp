#include "bench/store.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/crowd_file.h"
#include "core/input_error.h"
#include "core/json_reader.h"
#include "core/input_file.h"
#include "core/output_file.h"

namespace porca::bench {

namespace fs = std::filesystem;

std::optional<std::pair<nlohmann::json, sim::TrialResult>> read_trial_record(const std::string& line) {
  try {
    nlohmann::json j = nlohmann::json::parse(line);
    sim::TrialResult r = sim::TrialResult::from_json(j);
    if (!j.contains("trial") || !j["trial"].is_number_integer()) return std::nullopt;
    return std::make_pair(std::move(j), std::move(r));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

TrialStore::TrialStore(const std::string& dir, const nlohmann::json& config, bool resume, const std::string& flag,
                       const RecordCheck& check)
    : dir_(dir) {
  std::error_code ec;
  const fs::path manifest_path = fs::path(dir) / "manifest.json";
  const fs::path trials_path = fs::path(dir) / "trials.jsonl";
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw InputError(flag + " " + dir + ": exists and is not a directory");
  if (!resume && fs::is_directory(dir, ec) && !directory_is_empty(dir)) {
    throw InputError(flag + " " + dir + ": directory is not empty (use --resume to continue the run in it, or a new directory)");
  }
  if (resume && !fs::is_regular_file(manifest_path, ec)) {
    throw InputError("--resume: " + manifest_path.string() + " not found (nothing to resume)");
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError(flag + " " + dir + ": cannot create the directory (" + ec.message() + ")");
  lock_ = std::make_unique<DirectoryLock>(dir, flag);
  std::vector<std::string> kept;
  if (resume) {
    nlohmann::json old;
    try {
      old = read_json_file(manifest_path.string());
    } catch (const InputError& e) {
      throw InputError(std::string("--resume: ") + e.what());
    }
    if (!old.is_object() || !old.contains("config") || old["config"] != config) {
      throw InputError("--resume: " + manifest_path.string() +
                       " was written for another configuration (scenarios, planners, trials, seed "
                       "or params differ); use a new --out");
    }
    std::istringstream in(fs::exists(trials_path, ec)
                              ? read_input_file(trials_path.string(), kMaxTrialsFileBytes, "a trials.jsonl file")
                              : std::string());
    std::string line;
    long long number = 0;
    while (std::getline(in, line)) {
      ++number;
      auto record = read_trial_record(line);
      if (!record) continue;  // a line cut by a kill or a full disk: that trial runs again
      const auto& [j, r] = *record;
      if (check) check(j, r, trials_path.string() + ":" + std::to_string(number));
      if (done_.emplace(std::make_tuple(r.scenario, r.planner, j.at("trial").get<long long>()), r).second) {
        kept.push_back(line);
      }
    }
  } else if (!directory_is_empty(dir)) {  // filled between the check and the lock
    throw InputError(flag + " " + dir + ": directory is not empty (use --resume to continue the run in it, or a new directory)");
  }
  {
    const fs::path probe = fs::path(dir) / ".write-test";
    std::ofstream t(probe);
    if (!t) throw InputError(flag + " " + dir + ": directory is not writable");
    t.close();
    fs::remove(probe, ec);
  }
  // Rewrite the kept lines (a cut last line is dropped), then append.
  std::string text;
  for (const auto& l : kept) text += l + "\n";
  write_file_atomically(trials_path.string(), text);
  trials_path_ = trials_path.string();
  out_ = std::fopen(trials_path_.c_str(), "a");
  if (!out_) throw InputError(trials_path_ + ": cannot open for appending: " + os_error(errno));
}

TrialStore::~TrialStore() {
  if (out_) std::fclose(out_);
}

const sim::TrialResult* TrialStore::find(const std::string& scenario, const std::string& planner, long long trial) const {
  std::lock_guard<std::mutex> g(mutex_);
  const auto it = done_.find({scenario, planner, trial});
  return it == done_.end() ? nullptr : &it->second;
}

void TrialStore::add(const std::string& line, const std::string& scenario, const std::string& planner, long long trial,
                     const sim::TrialResult& r) {
  std::lock_guard<std::mutex> g(mutex_);
  if (!failure_.empty()) throw InputError(failure_);
  const auto key = std::make_tuple(scenario, planner, trial);
  if (done_.count(key)) return;  // a duplicate is not written twice
  errno = 0;
  const bool written = std::fwrite(line.data(), 1, line.size(), out_) == line.size() &&
                       std::fputc('\n', out_) != EOF && std::fflush(out_) == 0;
  if (!written) {
    failure_ = trials_path_ + ": appending a trial failed: " + os_error(errno ? errno : EIO) +
               "; the trials before it are kept (--resume continues once there is room)";
    throw InputError(failure_);
  }
  done_.emplace(key, r);
}

void TrialStore::write_manifest(const nlohmann::json& manifest) const {
  write((fs::path(dir_) / "manifest.json").filename().string(), manifest.dump(2) + "\n");
}

void TrialStore::write(const std::string& name, const std::string& content) const {
  write_file_atomically((fs::path(dir_) / name).string(), content);
}

}  // namespace porca::bench
