// Runs the porca binary as a user would, for tests of the command line and the files it writes.
#pragma once

#include <filesystem>
#include <string>

namespace porca::testing {

struct CommandResult {
  int status = -1;  ///< The exit status.
  std::string out;  ///< What it printed on stdout.
  std::string err;  ///< What it printed on stderr.
};

/// Runs `porca <args>` (args are passed to the shell as they are).
CommandResult run_porca(const std::string& args);
/// The same after the shell commands `prefix` (e.g. "ulimit -f 8; "), which must end so that the
/// binary's path can follow (with "exec " to replace the shell).
CommandResult run_porca_shell(const std::string& prefix, const std::string& args);

/// A fresh empty directory under the system's temporary directory, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `content` to the file `name` in this directory and returns its path.
  std::string write(const std::string& name, const std::string& content) const;

 private:
  std::filesystem::path path_;
};

std::string read_text(const std::string& path);

/// The shipped scenarios' directory, with a trailing slash.
inline const std::string kScenarios = std::string(PORCA_SOURCE_DIR) + "/scenarios/";

}  // namespace porca::testing
