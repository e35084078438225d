#pragma once
// What every fuzz target of tests/fuzz/ asserts besides "no crash, no leak, no undefined behaviour" (which
// the sanitizers check): bad input is refused by a snakebot::UserError whose message is one line, and
// nothing else escapes. A broken property aborts, which libFuzzer (and the replay driver) report as a
// crash with the input that caused it.
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "core/error.h"

namespace snakebot::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz property broken: %s\n", what.c_str());
  std::abort();
}

inline void require(bool holds, const std::string& what) {
  if (!holds) fail(what);
}

// The error line the CLI would print: not empty, no line break (README "Bad input").
inline void require_one_line(const UserError& e) {
  const std::string m = e.what();
  require(!m.empty(), "a UserError with an empty message");
  require(m.find_first_of("\r\n") == std::string::npos, "a UserError of more than one line: " + m);
}

// The value `parse()` returns, or nullopt when it refuses the input with a one-line UserError. Any other
// exception leaves the target, and libFuzzer reports it.
template <class Parse>
auto accepted(Parse parse) -> std::optional<decltype(parse())> {
  try {
    return parse();
  } catch (const UserError& e) {
    require_one_line(e);
    return std::nullopt;
  }
}

}  // namespace snakebot::fuzz
