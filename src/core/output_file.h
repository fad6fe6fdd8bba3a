// Writing results so that nothing is lost and nothing is clobbered (docs/RELIABILITY.md).
//
// - A file appears whole or not at all: it is written to a temporary beside it, created with an
//   unpredictable name (mkstemp: O_CREAT | O_EXCL, so no existing file or link is ever opened),
//   every write and the sync checked, then moved into place.
// - An output is never written through a link, and never replaces a file unasked: without
//   Replace::kAllowed the move refuses a file that appeared at the path meanwhile
//   (renameat2 RENAME_NOREPLACE), so a check before the work and the move after it cannot race.
// - Every failure is an InputError naming the path and the OS error ("No space left on device").
#pragma once

#include <string>

namespace porca {

enum class Replace { kNever, kAllowed };

/// Writes `content` to `path` atomically (above). Throws InputError when it cannot, leaving no
/// temporary behind; with Replace::kNever, also when `path` exists.
void write_file_atomically(const std::string& path, const std::string& content, Replace replace = Replace::kAllowed);

/// Before any work: `path` (given with `flag`) may be written. It must not exist unless `force`
/// (no command overwrites a result unasked), must not be a link or a directory, and its
/// directory is created if missing; a parent that is a file, or a directory that cannot be made,
/// is an InputError naming flag and path.
void prepare_output_file(const std::string& path, bool force, const std::string& flag);

/// "No space left on device (ENOSPC)": the OS's words for `error` and its name.
std::string os_error(int error);

}  // namespace porca
