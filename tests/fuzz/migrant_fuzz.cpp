// Fuzz target for cluster/migration.h: one message of migrants as it arrives from another island over MPI
// (genome XML texts separated by NUL bytes). At most --migrants texts are read; every one of them is
// refused with a reason or accepted; an accepted one respects the receiving island's gp.max_depth and gp.max_nodes and
// writes back to itself.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cluster/migration.h"
#include "core/config.h"
#include "gp/genome.h"
#include "gp/genome_xml.h"
#include "support/fuzz_check.h"

using namespace snakebot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const GpParams gp = load_config().gp;
  const std::string message(reinterpret_cast<const char*>(data), size);
  constexpr std::size_t kMigrants = 8;  // the sender's --migrants
  const cluster::Unpacked unpacked = cluster::unpack(message, kMigrants);
  fuzz::require(unpacked.texts.size() <= kMigrants, "more texts unpacked than --migrants");
  for (const std::string& xml : unpacked.texts) {
    std::string reason;
    const std::optional<gp::Genome> migrant = cluster::receive_migrant(xml, gp, reason);
    if (!migrant) {
      fuzz::require(!reason.empty() && reason.find('\n') == std::string::npos,
                    "a refused migrant without a one-line reason: " + reason);
      continue;
    }
    for (const gp::Expr* e : {&migrant->h, &migrant->v}) {
      fuzz::require(gp::depth(*e) <= gp.max_depth, "an accepted migrant deeper than gp.max_depth");
      fuzz::require(e->nodes.size() <= static_cast<std::size_t>(gp.max_nodes),
                    "an accepted migrant above gp.max_nodes");
    }
    const std::string written = gp::genome_to_xml(*migrant);
    fuzz::require(cluster::unpack(cluster::pack({written}), 1).texts == std::vector<std::string>{written},
                  "a written migrant does not survive pack and unpack");
  }
  return 0;
}
