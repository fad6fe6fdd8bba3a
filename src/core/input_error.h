// Errors in what a user gave us (files, flags, values). The CLI prints the message as one line
// and exits with status 2; anything else escaping is a bug.
#pragma once

#include <stdexcept>
#include <string>

namespace porca {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace porca
