// Fuzz target for gp/genome_xml.h: the genome XML reader, which reads every genome file and every migrant
// that arrives from another island. A text it accepts is a well-formed genome that the writer can write,
// and the writer's text reads back to the same genome and the same text, bit for bit.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gp/genome.h"
#include "gp/genome_xml.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto genome = fuzz::accepted([&] { return gp::parse_genome_xml(text, "input.xml"); });
  if (!genome) return 0;
  fuzz::require(gp::well_formed(genome->h, gp::Gene::H), "GenH of an accepted genome is not well formed");
  fuzz::require(gp::well_formed(genome->v, gp::Gene::V), "GenV of an accepted genome is not well formed");
  const std::string written = gp::genome_to_xml(*genome);  // std::invalid_argument escapes: a finding
  const auto again = fuzz::accepted([&] { return gp::parse_genome_xml(written, "written.xml"); });
  fuzz::require(again.has_value(), "the writer's text of an accepted genome is refused:\n" + written);
  fuzz::require(gp::canonical(*again) == gp::canonical(*genome), "the written genome reads back different");
  fuzz::require(gp::genome_to_xml(*again) == written, "the written text does not read back to itself");
  return 0;
}
