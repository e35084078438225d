#include "tasks/task.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "tasks/any_direction.h"
#include "tasks/forward.h"
#include "tasks/head_elevation.h"
#include "tasks/tunnel.h"

namespace snakebot::tasks {

Task::Task(const Config& config)
    : start_step_(static_cast<int>(std::lround(config.fitness.measure_from * config.trial.steps))),
      scale_(static_cast<double>(config.trial.steps) / (config.trial.steps - start_step_)) {}

void Task::frame(const sim::Frame& f) {
  if (f.step == start_step_) start_com_ = f.com;
  watch(f);
}

sim::Vec3 Task::measured_displacement(const sim::TrialResult& r) const {
  if (start_step_ == 0) return {r.com_end[0] - r.com_start[0], r.com_end[1] - r.com_start[1], 0};
  // A valid trial shows every frame; scoring one whose start frame was not seen is a programming error.
  if (!start_com_) throw std::logic_error("Task: the frame where the measured part begins was not seen");
  return {(r.com_end[0] - (*start_com_)[0]) * scale_, (r.com_end[1] - (*start_com_)[1]) * scale_, 0};
}

std::unique_ptr<Task> make_task(const Config& config) {
  switch (config.fitness.task) {
    case TaskKind::Any: return std::make_unique<AnyDirection>(config);
    case TaskKind::Forward: return std::make_unique<Forward>(config);
    case TaskKind::Tunnel: return std::make_unique<Tunnel>(config);
    case TaskKind::Head: return std::make_unique<HeadElevation>(config);
  }
  throw std::logic_error("make_task: a task without a class");
}

std::string fitness_scope(const Config& config) {
  const auto& f = config.fitness;
  std::string part;
  if (f.task == TaskKind::Head)
    part = fmt::format("head elevation over the final {:.0f} % of the trial", 100 * f.head_window);
  else if (f.measure_from > 0)
    part = fmt::format("displacement from {:.0f} % of the trial on, scaled to a whole trial", 100 * f.measure_from);
  else
    part = "the whole trial";
  if (f.confirm_finer > 0 && f.confirm_engine == ConfirmEngine::Other)
    part +=
        fmt::format(", the lower of {} at {} sub-steps and {} at {}", config.physics.engine, config.physics.substeps,
                    other_engine(config.physics.engine), config.physics.substeps * f.confirm_finer);
  else if (f.confirm_finer > 0)
    part += fmt::format(", the lower of {} and {} sub-steps", config.physics.substeps,
                        config.physics.substeps * f.confirm_finer);
  return part;
}

}  // namespace snakebot::tasks
