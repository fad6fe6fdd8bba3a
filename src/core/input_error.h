// Errors in what a user gave us (files, flags, values). The CLI prints the message as one line
// and exits with status 2; anything else escaping is a bug.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace porca {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// While one is alive on a thread, the field tables (core/field_table.h) note the InputError of a
/// field and read on, so that `porca validate` reports every bad field of a file at once. A
/// field that needs a failed one (Field::needing: the vehicle's goal must lie inside the world's
/// bounds) is skipped, not reported: its error would only follow from the first. Whoever made
/// the collector reports what it holds; everything else stops at its first error as always.
class InputErrorCollector {
 public:
  InputErrorCollector() : outer_(active_) { active_ = this; }
  ~InputErrorCollector() { active_ = outer_; }
  InputErrorCollector(const InputErrorCollector&) = delete;
  InputErrorCollector& operator=(const InputErrorCollector&) = delete;
  /// The collector of this thread, or null.
  static InputErrorCollector* active() { return active_; }
  /// Notes `message` once (two tables reading one key report it alike).
  void add(const std::string& message) {
    for (const auto& e : errors_) {
      if (e == message) return;
    }
    errors_.push_back(message);
  }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  static inline thread_local InputErrorCollector* active_ = nullptr;
  InputErrorCollector* outer_;
  std::vector<std::string> errors_;
};

}  // namespace porca
