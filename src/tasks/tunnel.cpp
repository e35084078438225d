#include "tasks/tunnel.h"

#include <cmath>

namespace snakebot::tasks {

Tunnel::Tunnel(const Config& config)
    : Task(config),
      body_length_(config.body.length()),
      control_dt_(config.trial.control_dt()),
      tunnel_(sim::worlds::tunnel_geometry(config.world, config.body)) {}

gp::Score Tunnel::score(const sim::TrialResult& trial) const {
  gp::Score r{trial, per_two_body_lengths(body_length_, std::abs(measured_displacement(trial)[1])), {}};
  if (com_.size() < 2) return r;
  const std::size_t last = com_.size() - 1;
  std::size_t exit = last + 1;  // none
  bool over_wall = false;
  for (std::size_t k = 0; k <= last && exit > last; ++k) {
    const double x = com_[k][0], y = com_[k][1];
    if (y < tunnel_.y_min || y > tunnel_.y_max)
      exit = k;
    else if (x < tunnel_.x_min || x > tunnel_.x_max)
      over_wall = true;
  }
  const std::size_t inside_end = exit > last ? last : exit;  // > 0: the COM starts in the tunnel's middle
  r.extra["tunnel_inside_velocity"] = std::abs(com_[inside_end][1] - com_[0][1]) / (inside_end * control_dt_);
  // Only a body that stayed between the walls has cleared the tunnel as the seed's Fig. 6c does; one that climbed
  // a wall and got past the end's Y from beside the tunnel has not, so it has no exit and no velocity after it.
  const bool left_through_end = exit <= last && !over_wall;
  if (left_through_end && exit < last) {
    r.extra["tunnel_after_velocity"] = std::abs(com_[last][1] - com_[exit][1]) / ((last - exit) * control_dt_);
  }
  if (left_through_end) r.extra["tunnel_exit_s"] = exit * control_dt_;
  r.extra["tunnel_over_wall"] = over_wall ? 1.0 : 0.0;
  return r;
}

}  // namespace snakebot::tasks
