// Fuzz target for core/damage_spec.h: the damage.spec string ("", "k:N" or "3,7,11") of a config or of
// `--set`. The first byte chooses the body's number of joints (1..100, the range body.segments allows),
// the rest is the spec. An accepted spec names each joint of the body at most once, in increasing order.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/damage_spec.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int joints = 1 + data[0] % 99;
  const std::string spec(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto damaged = fuzz::accepted([&] { return damaged_joints(spec, joints); });
  if (!damaged) return 0;
  for (std::size_t i = 0; i < damaged->size(); ++i) {
    const int j = (*damaged)[i];
    fuzz::require(j >= 0 && j < joints, "a damaged joint outside the body: " + std::to_string(j));
    fuzz::require(i == 0 || (*damaged)[i - 1] < j, "damaged joints not strictly increasing");
  }
  fuzz::require(!spec.empty() || damaged->empty(), "an empty spec damages a joint");
  return 0;
}
