#pragma once
// One ODE world: dynamics world, collision spaces, ground plane, obstacles, contact handling and its own
// threading implementation (PHYSICS-NOTES: worlds sharing ODE's default threading object abort when stepped
// from two threads). A World is used by one thread at a time; any number of Worlds may run in parallel.
//
// Collision spaces: the body and the ground share a simple space (15 spheres; pair order = creation order,
// as before obstacles existed, so the flat world is unchanged by them). Obstacles live in two hash spaces,
// static and dynamic, which scale to hundreds of boxes; each step collides body x body, body x static,
// body x dynamic, dynamic x dynamic and dynamic x static, in that order. Within each, ODE visits pairs in
// an order set by the order geoms were added and by the cells they occupy, never by memory addresses, so a
// world steps bit-identically run to run and in any thread. Static x static pairs are never tested.
#include <ode/ode.h>

#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"
#include "sim/physics_time.h"

namespace snakebot::sim::ode {

class World {
 public:
  // The physics section's gravity, ERP/CFM and solver and the contact section: all a world reads (the step
  // size comes with each step).
  // `radius`: the segments' (contact.rolling_resistance is a torque per normal force per radius).
  World(const PhysicsParams& physics, const ContactParams& contact, double radius);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }  // the body's space (with the ground)

  // Adds a box: static ones as bare geoms, dynamic ones as bodies with the same contact model.
  void add_obstacle(const Obstacle& box);
  // Every obstacle in the order added, read back from ODE: dynamic ones at their current pose.
  std::vector<Obstacle> obstacles() const;
  // The current poses of the dynamic obstacles only, in the order added (what a replay needs per frame).
  std::vector<ObstaclePose> dynamic_poses() const;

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
  void collide_all();

  const ContactParams contact_;
  const double rolling_rho_;  // dContactRolling's rho: contact.rolling_resistance x the segment radius
  const bool quick_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dSpaceID statics_ = nullptr;      // static obstacles
  dSpaceID dynamics_ = nullptr;     // dynamic obstacles
  std::vector<dGeomID> obstacles_;  // both kinds, in the order added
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

}  // namespace snakebot::sim::ode
