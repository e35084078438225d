#pragma once
// DIR/checkpoint.json (docs/GP.md "Checkpoint"): everything `evolve --resume DIR` needs to continue a run
// exactly as if it had never stopped -- the configuration, the generation index and population, the RNG
// state, the best so far, the stagnation counter, the fitness cache and the history. Written atomically
// after every generation.
#include <string>

#include "gp/engine.h"

namespace snakebot::gp {

inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  std::string config_toml;  // to_toml(config) of the run
  RunState state;
};

std::string checkpoint_json(const std::string& config_toml, const RunState& state);
// Throws snakebot::UserError "SOURCE: not a usable checkpoint: <problem>" for anything it cannot use.
Checkpoint parse_checkpoint(const std::string& text, const std::string& source);

void write_checkpoint(const std::string& path, const std::string& config_toml, const RunState& state);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace snakebot::gp
