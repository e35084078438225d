#pragma once
// Migration between islands (seed Section 2.2: genomes travel as their XML text). What is sent, how a
// message is framed, how an arrival is checked and where it enters the population. No MPI here: the
// transport is cluster/mpi_collectives.h, so all of this is testable in one process.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/genome.h"
#include "gp/individual.h"

namespace snakebot::cluster {

// One line of migration.log.
struct MigrationRecord {
  int generation = 0;  // the generation whose population the migrant was offered to
  int from = 0, to = 0;
  bool accepted = false;
  std::string reason;  // why it was rejected; empty when accepted
  bool operator==(const MigrationRecord&) const = default;
};

// The genome XML texts of the best `count` distinct members of an evaluated population, best first.
std::vector<std::string> emigrants(std::span<const gp::Individual> pop, int count);

// Several XML texts as one message. XML text cannot contain NUL, so NUL separates them unambiguously.
std::string pack(const std::vector<std::string>& texts);
// The texts of a message, at most `at_most` of them: an island sends --migrants texts, so a message that
// holds more is corrupt or hostile, and the rest are only counted (`surplus`), never copied.
struct Unpacked {
  std::vector<std::string> texts;
  std::size_t surplus = 0;
};
Unpacked unpack(const std::string& message, std::size_t at_most);

// Checks an arriving text the way a genome file is checked: the XML Schema (gp/genome_xml.h), then the
// run's size limits gp.max_depth and gp.max_nodes. Returns the genome, or nullopt with `reason` set.
std::optional<gp::Genome> receive_migrant(const std::string& xml, const GpParams& gp, std::string& reason);

// Puts `arrivals` in the places of the worst members of `pop` (an evaluated population), the first
// arrival in the worst place. At most pop.size() - 1 are placed, so an island never loses all its own
// genomes; the rest are dropped. Returns how many were placed.
std::size_t replace_worst(std::vector<gp::Genome>& population, std::span<const gp::Individual> pop,
                          const std::vector<gp::Genome>& arrivals);

// SNAKEBOT_TEST_CORRUPT_MIGRANT=1 makes island 0 truncate its first emigrant, for the test that a
// malformed message is rejected and logged on arrival.
bool corrupt_migrant_requested();
std::string corrupted(const std::string& xml);

}  // namespace snakebot::cluster
