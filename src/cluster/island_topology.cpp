#include "cluster/island_topology.h"

namespace snakebot::cluster {

std::string_view name(Topology topology) { return topology == Topology::Ring ? "ring" : "all"; }

std::optional<Topology> topology_named(std::string_view n) {
  for (Topology t : {Topology::Ring, Topology::All})
    if (name(t) == n) return t;
  return std::nullopt;
}

std::vector<int> destinations(Topology topology, int rank, int islands) {
  if (islands < 2) return {};
  if (topology == Topology::Ring) return {(rank + 1) % islands};
  std::vector<int> to;
  for (int r = 0; r < islands; ++r)
    if (r != rank) to.push_back(r);
  return to;
}

std::vector<int> sources(Topology topology, int rank, int islands) {
  if (islands < 2) return {};
  if (topology == Topology::Ring) return {(rank + islands - 1) % islands};
  return destinations(Topology::All, rank, islands);
}

}  // namespace snakebot::cluster
