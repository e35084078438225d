#pragma once
// Errors in what the user gave us (files, flags, config values). The CLI prints the message as one line
// on stderr and exits with status 2; everything else (bugs, I/O failures) is a different exit path.
#include <stdexcept>
#include <string>
#include <string_view>

namespace snakebot {

// `text` on one printable line: a line break or other control character (which a message may quote from
// the input: a TOML parser's "saw '\n'", a damage spec, a file name) becomes an escape such as \n or \x01.
inline std::string one_line(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

class UserError : public std::runtime_error {
 public:
  // The message is kept on one line (one_line), whatever input it quotes.
  explicit UserError(const std::string& message) : std::runtime_error(one_line(message)) {}
};

}  // namespace snakebot
