#include "cli/result_json.h"

namespace snakebot::cli {

nlohmann::ordered_json to_json(const sim::TrialResult& r) {
  return {
      {"fitness", r.fitness},
      {"distance", r.distance},
      {"velocity", r.velocity},
      {"heading_deg", r.heading_deg},
      {"valid", r.valid},
      {"flags", r.flags},
      {"com_start", r.com_start},
      {"com_end", r.com_end},
      {"max_com_rise", r.max_com_rise},
      {"max_airborne_s", r.max_airborne_s},
      {"head_height_final", r.head_height_final},
      {"nonfinite_outputs", r.nonfinite_outputs},
      {"extra", r.extra},  // the task's own figures (docs/TASKS.md); {} for any and forward
  };
}

}  // namespace snakebot::cli
