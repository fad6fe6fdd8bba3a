// Reading an input file, the one way every reader does: a regular file only (a directory, a FIFO,
// a device or a socket is refused before it is opened, so nothing blocks on a FIFO without a
// writer), and no larger than the limit of its kind, checked before a byte is read (a 2 GiB file
// is refused at once, not read into memory first). Errors are InputError naming the file, what
// it is, and the limit (docs/RELIABILITY.md).
#pragma once

#include <cstddef>
#include <string>

namespace porca {

/// Limits per kind of input, in bytes: far above any file porca writes or ships (a 6-minute
/// trace of 150 people is about 10 MB; Table II's trials.jsonl about 3 MB).
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t{256} << 20;   ///< Scenarios, traces, summaries, manifests.
inline constexpr std::size_t kMaxCsvFileBytes = std::size_t{256} << 20;    ///< Agents, trajectories.
inline constexpr std::size_t kMaxTrialsFileBytes = std::size_t{1} << 30;   ///< trials.jsonl of a run or a shard.

/// The whole content of the regular file `path` (a `kind` such as "a scenario file" names it in
/// messages), at most `max_bytes`. Throws InputError.
std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& kind);

/// `text` without a leading UTF-8 byte order mark (spreadsheet programs write one before a CSV
/// header).
std::string without_bom(std::string text);

}  // namespace porca
