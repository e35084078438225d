#pragma once
// The JSON form of a score: the contract of `eval --json` (README "Using it", docs/GP.md), also the form of
// best.json, checkpoints and recordings. "fitness", then the trial's measurements as sim/trial_json.h writes
// them, then the task's figures as the object "extra".
#include <nlohmann/json.hpp>

#include "gp/score.h"

namespace snakebot::gp {

nlohmann::ordered_json to_json(const Score& s);
// The inverse of to_json. A key it does not know is an error (std::invalid_argument), as are missing keys
// and wrong types (nlohmann::json exceptions): a field added to to_json but not here would otherwise be
// lost on resume, and the checkpoint round-trip test catches it this way.
Score score_from_json(const nlohmann::ordered_json& j);

}  // namespace snakebot::gp
