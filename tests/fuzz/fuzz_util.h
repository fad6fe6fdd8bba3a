// Shared by the libFuzzer targets: a scratch file per process for readers that take paths, and
// the rule that bad input must be an InputError (any other exception, a crash, a hang or a
// sanitizer report is a finding).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace porca::fuzz {

/// A file in /tmp unique to this process and `name`, holding `size` bytes of `data`.
inline std::string scratch_file(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = "/tmp/porca-fuzz-" + std::to_string(::getpid()) + "-" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace porca::fuzz
