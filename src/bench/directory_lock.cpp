#include "bench/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/input_error.h"

namespace porca::bench {

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& flag) {
  const std::string path = (std::filesystem::path(dir) / kFile).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError(flag + " " + dir + ": cannot create its lock file (" + std::strerror(errno) + ")");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(flag + " " + dir + ": another porca process is writing this directory (wait for it, or use another)");
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

bool directory_is_empty(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const auto name = entry.path().filename();
    if (name == DirectoryLock::kFile) continue;
    // What a run killed before its first manifest leaves (the store opens trials.jsonl first):
    // no trial finished, nothing to lose, and --resume has no manifest to go by.
    if (name == "trials.jsonl" && entry.is_regular_file(ec) && entry.file_size(ec) == 0) continue;
    return false;
  }
  return true;
}

}  // namespace porca::bench
