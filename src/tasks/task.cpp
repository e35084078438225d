#include "tasks/task.h"

#include <stdexcept>

#include "tasks/any_direction.h"
#include "tasks/forward.h"
#include "tasks/head_elevation.h"
#include "tasks/tunnel.h"

namespace snakebot::tasks {

std::unique_ptr<Task> make_task(const Config& config) {
  const std::string& name = config.fitness.task;
  if (name == "any") return std::make_unique<AnyDirection>(config);
  if (name == "forward") return std::make_unique<Forward>(config);
  if (name == "tunnel") return std::make_unique<Tunnel>(config);
  if (name == "head") return std::make_unique<HeadElevation>(config);
  // The config loader admits only the names above.
  throw std::logic_error("make_task: unknown task " + name);
}

}  // namespace snakebot::tasks
