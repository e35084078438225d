#pragma once
// Who sends migrants to whom (docs/CLUSTER.md "Topology"). A ring keeps islands apart for longest (a good
// genome needs K-1 migrations to reach every island), so it is the default; `all` mixes fastest.
#include <optional>
#include <string_view>
#include <vector>

namespace snakebot::cluster {

enum class Topology { Ring, All };

std::string_view name(Topology topology);  // "ring", "all"
std::optional<Topology> topology_named(std::string_view name);

// The islands that island `rank` of `islands` sends its emigrants to, ascending; empty for a lone island.
std::vector<int> destinations(Topology topology, int rank, int islands);
// The islands that send to `rank`, ascending: migrants are inserted in this order, so it is fixed.
std::vector<int> sources(Topology topology, int rank, int islands);

}  // namespace snakebot::cluster
