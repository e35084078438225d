// Fuzz target for gp/checkpoint.h: checkpoint.json, which `--resume` reads (and an island reads for its
// own state). An accepted checkpoint writes (checkpoint_json) a text that reads back to the same text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gp/checkpoint.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto checkpoint = fuzz::accepted([&] { return gp::parse_checkpoint(text, "checkpoint.json"); });
  if (!checkpoint) return 0;
  fuzz::require(!checkpoint->state.population.empty(), "an accepted checkpoint has no population");
  const std::string written = gp::checkpoint_json(checkpoint->config_toml, checkpoint->state);
  const auto again = fuzz::accepted([&] { return gp::parse_checkpoint(written, "written.json"); });
  fuzz::require(again.has_value(), "the written text of an accepted checkpoint is refused");
  fuzz::require(gp::checkpoint_json(again->config_toml, again->state) == written,
                "the written checkpoint does not read back to itself");
  return 0;
}
