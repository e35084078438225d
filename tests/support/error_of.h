#pragma once
// The message of the snakebot::UserError a call throws, for tests of bad input: "" when it throws none.
#include <functional>
#include <string>

#include "core/error.h"

namespace snakebot::test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace snakebot::test
