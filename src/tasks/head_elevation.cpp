#include "tasks/head_elevation.h"

#include <algorithm>
#include <cmath>

namespace snakebot::tasks {

HeadElevation::HeadElevation(const Config& config)
    : Task(config),
      first_step_(config.trial.steps -
                  std::max(1, static_cast<int>(std::lround(config.fitness.head_window * config.trial.steps))) + 1),
      radius_(config.body.radius),
      body_length_(config.body.length()),
      target_(config.fitness.head_target_diameters * 2 * config.body.radius),
      drift_weight_(config.fitness.head_drift_weight) {}

void HeadElevation::watch(const sim::Frame& f) {
  if (f.step < first_step_) return;
  sum_ += f.position.back()[2] - radius_;
  ++count_;
}

gp::Score HeadElevation::score(const sim::TrialResult& trial) const {
  const double elevation = count_ > 0 ? sum_ / count_ : 0;
  gp::Score r{trial, std::max(0.0, 100.0 * (elevation - drift_weight_ * trial.distance) / target_), {}};
  r.extra["head_elevation_diameters"] = elevation / (2 * radius_);
  r.extra["head_elevation_pct_length"] = 100.0 * elevation / body_length_;
  r.extra["head_drift"] = trial.distance;
  return r;
}

}  // namespace snakebot::tasks
