// Fuzz target for report/recording.h: recording.json, which `snakebot replay` and the report pages read
// back. An accepted recording writes (recording_text) a text that reads back to the same text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "report/recording.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto recording = fuzz::accepted([&] { return report::parse_recording(text, "input.json"); });
  if (!recording) return 0;
  fuzz::require(!recording->frames.empty(), "an accepted recording has no frames");
  const std::string written = report::recording_text(*recording);
  const auto again = fuzz::accepted([&] { return report::parse_recording(written, "written.json"); });
  fuzz::require(again.has_value(), "the written text of an accepted recording is refused");
  fuzz::require(report::recording_text(*again) == written, "the written recording does not read back to itself");
  return 0;
}
