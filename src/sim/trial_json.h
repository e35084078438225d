#pragma once
// The JSON form of a trial's measurements: the body of a score's JSON (gp/score_json.h), which is the
// contract of `eval --json` (README "Using it", docs/GP.md) and the form of best.json, checkpoints and
// recordings.
#include <nlohmann/json.hpp>

#include "sim/trial.h"

namespace snakebot::sim {

nlohmann::ordered_json to_json(const TrialResult& r);
// The inverse of to_json. A key it does not know is an error (std::invalid_argument), as are missing keys
// and wrong types (nlohmann::json exceptions): a field added to to_json but not here would otherwise be
// lost on resume, and the checkpoint round-trip test catches it this way.
TrialResult trial_result_from_json(const nlohmann::ordered_json& j);

}  // namespace snakebot::sim
