#include "cli/scenario_options.h"

namespace snakebot::cli {

void ScenarioOptions::add_to(CLI::App& command) {
  command.add_option("--world", world, "World: flat, boxes, burial, rugged, pen, tunnel (sets world.name)");
  command.add_option("--damage", damage, "Damaged joints: k:N (N spread evenly) or 3,7,11 (sets damage.spec)")
      ->each([this](const std::string&) { damage_given = true; });
  command.add_option("--task", task, "Fitness: any, forward, tunnel, head (sets fitness.task)");
}

std::vector<FlagValue> ScenarioOptions::values() const {
  std::vector<FlagValue> out;
  if (!world.empty()) out.push_back({"--world", "world.name", world});
  if (damage_given) out.push_back({"--damage", "damage.spec", damage});
  if (!task.empty()) out.push_back({"--task", "fitness.task", task});
  return out;
}

}  // namespace snakebot::cli
