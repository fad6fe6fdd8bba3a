// An exclusive lock on an output directory (DIR/.lock, flock): two porca processes can never
// write one bench or sweep directory at once (two `--resume` runs would interleave their trial
// records while each manifest says complete). The lock is the kernel's: it goes with the process,
// so a killed run leaves nothing to clean up.
#pragma once

#include <string>

namespace porca::bench {

class DirectoryLock {
 public:
  /// Locks `dir` (which must exist) or throws InputError naming `flag` and dir.
  DirectoryLock(const std::string& dir, const std::string& flag);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  /// The lock file's name inside the directory (not counted as content).
  static constexpr const char* kFile = ".lock";

 private:
  int fd_ = -1;
};

/// Is `dir` empty but for the lock file (and an empty trials.jsonl: a run killed before it wrote
/// anything)?
bool directory_is_empty(const std::string& dir);

}  // namespace porca::bench
