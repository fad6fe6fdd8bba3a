#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "core/input_error.h"
#include "core/output_file.h"

namespace porca {

namespace {

std::string what_it_is(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open the file (" + os_error(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is " + what_it_is(st.st_mode) + ", not " + kind);
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw InputError(path + ": " + std::to_string(st.st_size) + " bytes; " + kind + " may have at most " +
                     std::to_string(max_bytes));
  }
  // O_NONBLOCK: should the path have become a FIFO since the stat, open does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open the file (" + os_error(errno) + ")");
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    ::close(fd);
    throw InputError(path + ": is " + what_it_is(opened.st_mode) + ", not " + kind);
  }
  std::string out;
  out.resize(static_cast<std::size_t>(opened.st_size));
  std::size_t have = 0;
  char extra = 0;
  while (true) {
    char* at = have < out.size() ? out.data() + have : &extra;
    const std::size_t room = have < out.size() ? out.size() - have : 1;
    const ssize_t n = ::read(fd, at, room);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw InputError(path + ": cannot read the file (" + os_error(e) + ")");
    }
    if (n == 0) break;
    if (at == &extra) {  // it grew since the stat
      ::close(fd);
      throw InputError(path + ": grew while it was read; " + kind + " may have at most " + std::to_string(max_bytes) +
                       " bytes");
    }
    have += static_cast<std::size_t>(n);
  }
  ::close(fd);
  out.resize(have);
  return out;
}

std::string without_bom(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

}  // namespace porca
