#include "gp/score_json.h"

#include "core/json_row.h"
#include "sim/trial_json.h"

namespace snakebot::gp {

nlohmann::ordered_json to_json(const Score& s) {
  nlohmann::ordered_json j = {{"fitness", s.fitness}};
  j.update(sim::to_json(s.trial));
  j["extra"] = s.extra;  // the task's own figures (docs/TASKS.md); {} for any and forward
  return j;
}

Score score_from_json(const nlohmann::ordered_json& j) {
  nlohmann::ordered_json trial = j;
  trial.erase("fitness");
  trial.erase("extra");
  Score s;
  s.trial = sim::trial_result_from_json(trial);  // which rejects the keys neither knows
  const JsonRow row(j);
  row.read("fitness", s.fitness);
  row.read("extra", s.extra);
  return s;
}

}  // namespace snakebot::gp
