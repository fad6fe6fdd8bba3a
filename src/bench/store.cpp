#include "bench/store.h"

#include <filesystem>
#include <fstream>

#include "sim/crowd_file.h"
#include "core/input_error.h"

namespace porca::bench {

namespace fs = std::filesystem;

TrialStore::TrialStore(const std::string& dir, const nlohmann::json& config, bool resume, const std::string& flag)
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
      std::ifstream in(manifest_path);
      old = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      throw InputError("--resume: " + manifest_path.string() + " is not valid JSON");
    }
    if (!old.is_object() || !old.contains("config") || old["config"] != config) {
      throw InputError("--resume: " + manifest_path.string() +
                       " was written for another configuration (scenarios, planners, trials, seed "
                       "or params differ); use a new --out");
    }
    std::ifstream in(trials_path);
    std::string line;
    while (std::getline(in, line)) {
      try {
        const auto j = nlohmann::json::parse(line);
        const auto r = sim::TrialResult::from_json(j);
        if (done_.emplace(std::make_tuple(r.scenario, r.planner, j.at("trial").get<long long>()), r).second) {
          kept.push_back(line);
        }
      } catch (const std::exception&) {
        // A line cut by a kill: that trial runs again.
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
  out_ = std::fopen(trials_path.string().c_str(), "a");
  if (!out_) throw InputError(trials_path.string() + ": cannot open for appending");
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
  if (!done_.emplace(std::make_tuple(scenario, planner, trial), r).second) return;  // a duplicate is not written twice
  std::fwrite(line.data(), 1, line.size(), out_);
  std::fputc('\n', out_);
  std::fflush(out_);
}

void TrialStore::write_manifest(const nlohmann::json& manifest) const {
  write((fs::path(dir_) / "manifest.json").filename().string(), manifest.dump(2) + "\n");
}

void TrialStore::write(const std::string& name, const std::string& content) const {
  write_file_atomically((fs::path(dir_) / name).string(), content);
}

}  // namespace porca::bench
