#include "core/output_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/input_error.h"

namespace porca {

namespace {

namespace fs = std::filesystem;

const char* errno_name(int e) {
  switch (e) {
    case ENOSPC: return "ENOSPC";
    case EDQUOT: return "EDQUOT";
    case EACCES: return "EACCES";
    case EPERM: return "EPERM";
    case EEXIST: return "EEXIST";
    case ENOENT: return "ENOENT";
    case EISDIR: return "EISDIR";
    case ELOOP: return "ELOOP";
    case EROFS: return "EROFS";
    case EIO: return "EIO";
    case EFBIG: return "EFBIG";
    default: return "";
  }
}

/// Moves `from` to `to`, refusing an existing `to` unless `replace`.
int move_into_place(const std::string& from, const std::string& to, Replace replace) {
  if (replace == Replace::kAllowed) return ::rename(from.c_str(), to.c_str());
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return -1;
  // A file system without RENAME_NOREPLACE: link() refuses an existing target as well.
  if (::link(from.c_str(), to.c_str()) != 0) return -1;
  ::unlink(from.c_str());
  return 0;
}

}  // namespace

std::string os_error(int error) {
  const std::string name = errno_name(error);
  return std::string(std::strerror(error)) + (name.empty() ? "" : " (" + name + ")");
}

void write_file_atomically(const std::string& path, const std::string& content, Replace replace) {
  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  std::string name = (fs::path(dir) / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> tmp(name.begin(), name.end());
  tmp.push_back('\0');
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw InputError(path + ": cannot write beside it in " + dir + ": " + os_error(errno));
  const std::string tmp_path(tmp.data());
  const auto fail = [&](const std::string& what, int error) {
    ::close(fd);
    ::unlink(tmp_path.c_str());
    throw InputError(path + ": " + what + ": " + os_error(error));
  };
  // mkstemp makes the file 0600; results are for others to read too (as the umask allows).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) fail("cannot set permissions", errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("write failed", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp_path.c_str());
    throw InputError(path + ": write failed: " + os_error(e));
  }
  if (move_into_place(tmp_path, path, replace) != 0) {
    const int e = errno;
    ::unlink(tmp_path.c_str());
    if (e == EEXIST) throw InputError(path + ": appeared while this ran (use --force to overwrite it)");
    throw InputError(path + ": cannot move the written file into place: " + os_error(e));
  }
}

void prepare_output_file(const std::string& path, bool force, const std::string& flag) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty()) throw InputError(flag + ": an empty path");
  const auto status = fs::symlink_status(p, ec);
  if (fs::is_symlink(status)) throw InputError(flag + " " + path + ": is a symbolic link (outputs are never written through one)");
  if (fs::is_directory(status)) throw InputError(flag + " " + path + ": is a directory");
  if (fs::exists(status) && !force) throw InputError(flag + " " + path + ": exists (use --force to overwrite it)");
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  for (fs::path q = parent; !q.empty(); q = q.parent_path()) {
    if (fs::exists(q, ec) && !fs::is_directory(q, ec)) {
      throw InputError(flag + " " + path + ": " + q.string() + " is a file, not a directory");
    }
    if (q == q.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (ec) throw InputError(flag + " " + path + ": cannot create " + parent.string() + " (" + ec.message() + ")");
}

}  // namespace porca
