#pragma once
// The one checked reading of a number from text the program did not just compute (a CSV cell, a summary's
// table cell): the whole text must be the number, so that "12abc" or "" is an error where std::stod would
// read 12 or throw a message that names nothing. Callers turn nullopt into a UserError naming the file,
// the place and the text.
#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace snakebot {

// `text` as a double by std::from_chars (what fmt and std::to_chars write, "nan" and "inf" included; no
// leading space or '+', nothing after the number), or nullopt; also nullopt for a magnitude beyond double.
inline std::optional<double> parse_double(std::string_view text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace snakebot
