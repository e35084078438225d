#include "tasks/joint_spread.h"

#include <algorithm>
#include <vector>

#include "gp/genome_controller.h"
#include "sim/joint_stops.h"
#include "tasks/terminal_binding.h"

namespace snakebot::tasks {

double commanded_joint_spread(const Config& config, const gp::Genome& genome) {
  gp::GenomeController controller(genome, terminal_binding(config));
  const int joints = config.body.segments - 1;
  const double stop = sim::stop_radians(config.actuator);
  std::vector<double> h(joints), v(joints);
  double sum = 0;
  for (int t = 0; t < config.trial.steps; ++t) {
    controller.desired_angles(t, h, v);
    for (auto* angles : {&h, &v}) {
      sim::clamp_to_stops(*angles, stop);
      const auto [lo, hi] = std::minmax_element(angles->begin(), angles->end());
      sum += (*hi - *lo) / 2;  // each actuator's half range, summed over the two
    }
  }
  return sum / config.trial.steps;
}

}  // namespace snakebot::tasks
