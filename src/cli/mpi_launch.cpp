#include "cli/mpi_launch.h"

#include <cstdlib>
#include <string>
#include <utility>

namespace snakebot::cli {
namespace {

std::optional<int> env_int(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return std::nullopt;
  try {
    return std::stoi(v);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<MpiLaunch> mpi_launch() {
  for (const auto& [size, rank] :
       {std::pair{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"}, std::pair{"PMI_SIZE", "PMI_RANK"}}) {
    const std::optional<int> s = env_int(size), r = env_int(rank);
    if (s && r && *s >= 1 && *r >= 0 && *r < *s) return MpiLaunch{*s, *r};
  }
  return std::nullopt;
}

bool secondary_rank() {
  const std::optional<MpiLaunch> launch = mpi_launch();
  return launch && launch->rank != 0;
}

}  // namespace snakebot::cli
