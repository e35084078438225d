// Fuzz target for core/config.h: a TOML config file followed by `--set` overrides, as `snakebot evolve
// --config FILE --set k=v ...` reads them. The input is the file's text; every line after a line "#--set"
// (a TOML comment, so corpus files stay valid TOML) is one override. An accepted config writes (to_toml)
// a text that reads back to the same config and the same text.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n#--set\n";
  const std::size_t split = input.find(marker);
  const std::string file = input.substr(0, split);
  std::vector<std::string> overrides;
  if (split != std::string::npos) {
    std::size_t begin = split + marker.size();
    while (begin < input.size()) {
      const std::size_t end = std::min(input.find('\n', begin), input.size());
      overrides.push_back(input.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  const auto config = fuzz::accepted([&] { return load_config_texts({{"input.toml", file}}, overrides); });
  if (!config) return 0;
  const std::string written = to_toml(*config);
  const auto again = fuzz::accepted([&] { return config_from_toml(written, "written.toml"); });
  fuzz::require(again.has_value(), "the written text of an accepted config is refused:\n" + written);
  fuzz::require(to_toml(*again) == written, "the written config does not read back to itself");
  return 0;
}
