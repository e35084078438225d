#pragma once
// Errors in what the user gave us (files, flags, config values). The CLI prints the message as one line
// on stderr and exits with status 2; everything else (bugs, I/O failures) is a different exit path.
#include <stdexcept>
#include <string>

namespace snakebot {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace snakebot
