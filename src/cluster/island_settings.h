#pragma once
// How the islands of `evolve --islands` exchange genomes (docs/CLUSTER.md "Choosing K, M, N"). They are
// CLI flags, not config keys, because the config registry belongs to the single-population run; the run
// directory records them in archipelago.json, and --resume takes them from there.
#include <nlohmann/json.hpp>

#include "cluster/island_topology.h"

namespace snakebot::cluster {

struct IslandSettings {
  int migration_interval = 5;  // M: migrate into the populations of generations M, 2M, ...
  int migrants = 2;            // N: each island sends its best N distinct genomes to every destination
  Topology topology = Topology::Ring;
  bool operator==(const IslandSettings&) const = default;
};

nlohmann::ordered_json to_json(const IslandSettings& s);
// Throws snakebot::UserError "SOURCE: ..." for missing or out-of-range values.
IslandSettings island_settings_from_json(const nlohmann::ordered_json& j, const std::string& source);

// The RNG seed of island `rank` in a run seeded `seed`: island 0 keeps the run's seed, so a lone island
// is exactly today's `evolve`; the others take well-separated streams (splitmix64 of seed and rank).
long long island_seed(long long seed, int rank);

}  // namespace snakebot::cluster
