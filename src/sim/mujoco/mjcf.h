#pragma once
// The Snakebot of seed Table 2 and a world's obstacles as a MuJoCo model (MJCF text, loaded from memory:
// sim/mujoco/mujoco_model.h). The body is ODE's (sim/ode/snake_body.h) in generalized coordinates:
//   segment 0 is the root with a free joint; segment j+1 is a child of segment j, at 2 R along +Y;
//   the universal joint between them is two hinges at their contact point, listed in the order MuJoCo
//   composes them: "h{j}" about X (fixed on segment j), then "v{j}" about Z (fixed on segment j+1) -
//   the two axes of ODE's universal joint, with ODE's signs (the hinges turn about -X and -Z, so that, as in
//   ODE, a negative h{j} lifts segment j+1);
//   both hinges stop at +-actuator.stop_deg; one motor actuator per hinge ("ah{j}", "av{j}"), torque
//   bounded by actuator.max_force; the servo that sets them is sim/mujoco/mujoco_scene.cpp.
// Segments are spheres of body.segment_mass; obstacles are boxes (static: geoms of the world body;
// dynamic: bodies with a free joint). Coulomb friction contact.mu on every pair (condim 3, no rolling or
// torsional friction, as ODE's contacts). MuJoCo never collides a body with its parent, so neighbouring
// segments do not collide, as in ODE. Names: segment bodies and geoms "seg{i}", obstacles "box{k}".
#include <string>
#include <vector>

#include "sim/obstacle.h"
#include "sim/scene_config.h"

namespace snakebot::sim::mujoco {

struct MjcfOptions {
  double timestep = 0;       // seconds per MuJoCo step
  bool held = false;         // the body welded to the world in its rest pose (settling boxes on it)
  std::vector<int> frozen;   // joints locked straight (damage.mode "frozen")
  std::vector<int> damaged;  // joints without actuators (damage.spec, either mode)
};

// From `config` it reads the body, actuator, contact.mu, physics.gravity and mujoco sections; the step and the
// damaged joints are `options`' (the model settling boxes on the held body has neither damage nor servo).
std::string snake_mjcf(const SceneConfig& config, const std::vector<Obstacle>& obstacles, const MjcfOptions& options);

}  // namespace snakebot::sim::mujoco
