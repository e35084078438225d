#pragma once
// The limits for hostile input (docs/HARDENING.md "Limits"), in one place: a file, config, genome,
// checkpoint, recording or migrant message that asks for more is refused with one line before the memory
// it asks for is allocated. Each limit is far above anything Snakebot writes itself.
#include <cstddef>
#include <cstdint>

namespace snakebot {

// The largest input file read (core/files.h): a full-size checkpoint is about 5 MB, the recording of a
// trial of trial.steps' maximum 100,000 steps about 300 MB.
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{512} << 20;

// The largest genome text (a file or a migrant), refused before libxml2 parses it: the text of two
// expressions of kMaxExpressionNodes nodes at the deepest indentation fits.
inline constexpr std::size_t kMaxGenomeBytes = std::size_t{64} << 20;

// The most segments a body may have (body.segments; also the most a recording may hold).
inline constexpr int kMaxSegments = 100;

// The largest gp.population and gp.generations (also the most a checkpoint may hold).
inline constexpr int kMaxPopulation = 1'000'000;
inline constexpr int kMaxGenerations = 1'000'000;

// The largest gp.max_nodes, and the most nodes an expression read from a file or a migrant may have.
inline constexpr int kMaxExpressionNodes = 100'000;

// The most genome nodes a population may need at its worst (gp.population x gp.max_nodes x 2 expressions):
// about 1.6 GB of nodes, plus their texts in a checkpoint.
inline constexpr long long kMaxPopulationNodes = 100'000'000;

}  // namespace snakebot
