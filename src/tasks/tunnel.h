#pragma once
// tunnel (seed Section 3.1, Fig. 6): forward fitness (as the forward task, the same measured part) in the tunnel world,
// plus the velocities the seed describes: fast inside the tunnel, dropping once the body clears it. From the centre of
// mass at every control step:
//   tunnel_inside_velocity  |dy| / time from the start to the first step the COM is outside the tunnel's
//                           Y extent (or to the end, if it never leaves)               units/s
//   tunnel_after_velocity   |dy| / time from that step to the end; absent unless it left through the end
//                           (below), or if it left at the last step                    units/s
//   tunnel_exit_s           when the COM left the tunnel's Y extent through its end; absent if it never did,
//                           or if it had climbed over a wall first (it got past the end from beside the tunnel)
//   tunnel_over_wall        1 if the COM was ever beside the tunnel (beyond a wall's inner face while
//                           within its Y extent): the body climbed out sideways; else 0
// The config requires world.name = "tunnel" with this task (core/config.cpp).
#include <vector>

#include "sim/worlds/tunnel.h"
#include "tasks/task.h"

namespace snakebot::tasks {

class Tunnel : public Task {
 public:
  explicit Tunnel(const Config& config);
  void watch(const sim::Frame& f) override { com_.push_back(f.com); }
  gp::Score score(const sim::TrialResult& trial) const override;

 private:
  double body_length_, control_dt_;
  sim::worlds::TunnelGeometry tunnel_;
  std::vector<sim::Vec3> com_;  // per frame (frame k = control step k)
};

}  // namespace snakebot::tasks
