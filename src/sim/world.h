#pragma once
// One ODE world: dynamics world, collision space, ground plane, contact handling and its own threading
// implementation (PHYSICS-NOTES: worlds sharing ODE's default threading object abort when stepped from
// two threads). A World is used by one thread at a time; any number of Worlds may run in parallel.
#include <ode/ode.h>

#include <vector>

#include "core/config.h"

namespace snakebot::sim {

// Nanoseconds spent inside ODE's collision detection and stepping, summed over all worlds and threads
// since the start of the process. The benchmarks use it to show the share of time spent outside ODE.
long long ode_time_ns();

class World {
 public:
  explicit World(const Config& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }

  // Marks a geom as segment `index` of the body: contacts with non-segment geoms count as support.
  static void tag_segment(dGeomID geom, int index);

  // One physics step of dt: collide, step (exact or quick solver), clear contacts. Afterwards,
  // supported(i) tells whether segment i touched the ground or an obstacle during this step.
  // Throws OdeFailure when ODE reports an internal error (non-finite state).
  void step(double dt);
  // ODE's ERP/CFM for a spring of stiffness kp and damping kd at step h (ODE manual, "Joint error and the ERP").
  static double spring_erp(double h, double kp, double kd) { return h * kp / (h * kp + kd); }
  static double spring_cfm(double h, double kp, double kd) { return 1.0 / (h * kp + kd); }
  bool supported(int segment) const { return supported_[segment] != 0; }
  bool any_supported() const;
  void resize_segments(int n) { supported_.assign(n, 0); }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide_pair(dGeomID a, dGeomID b);

  const ContactParams contact_;
  const bool quick_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dGeomID ground_ = nullptr;
  std::vector<char> supported_;
  std::vector<dContact> scratch_;
  // Set when ODE failed inside a step: its threading objects are then in a state whose destructors
  // assert, so the world is deliberately leaked instead of destroyed (a rare, flagged trial).
  bool poisoned_ = false;
  double contact_erp_ = 0, contact_cfm_ = 0;  // for the current step size
};

}  // namespace snakebot::sim
