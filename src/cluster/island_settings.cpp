#include "cluster/island_settings.h"

#include <fmt/format.h>

#include <cstdint>

#include "core/error.h"

namespace snakebot::cluster {

nlohmann::ordered_json to_json(const IslandSettings& s) {
  return {{"migration_interval", s.migration_interval},
          {"migrants", s.migrants},
          {"topology", std::string(name(s.topology))}};
}

IslandSettings island_settings_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  try {
    IslandSettings s;
    s.migration_interval = j.at("migration_interval").get<int>();
    s.migrants = j.at("migrants").get<int>();
    const auto topology = topology_named(j.at("topology").get<std::string>());
    if (!topology) throw UserError(fmt::format("{}: unknown topology {}", source, j.at("topology").dump()));
    s.topology = *topology;
    if (s.migration_interval < 1 || s.migrants < 0)
      throw UserError(fmt::format("{}: migration_interval must be >= 1 and migrants >= 0", source));
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: island settings: {}", source, e.what()));
  }
}

long long island_seed(long long seed, int rank) {
  if (rank == 0) return seed;
  std::uint64_t z = static_cast<std::uint64_t>(seed) ^ (static_cast<std::uint64_t>(rank) * 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  // gp.seed is a non-negative long long (the --seed check); keep 63 bits.
  return static_cast<long long>(z >> 1);
}

}  // namespace snakebot::cluster
