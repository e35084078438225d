#pragma once
// The JSON form of a trial result: the contract of `eval --json` (DESIGN.md), also embedded in run outputs.
#include <nlohmann/json.hpp>

#include "sim/trial.h"

namespace snakebot::cli {

nlohmann::ordered_json to_json(const sim::TrialResult& r);

}  // namespace snakebot::cli
