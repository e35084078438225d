#pragma once
// What a scene (sim/scene.h) is built from, in either engine: the body, its actuators, the contact model,
// the engine's settings and the damage, and the physics step it will be stepped at. Nothing of the
// world's layout (the obstacles come built and settled, sim/settle.h) or of the trial (its length, servo
// and validity rules, sim/trial_config.h). The engines' parts take less still: ode::World the physics and
// contact sections, ode::SnakeBody the body and actuator ones.
#include "core/config.h"

namespace snakebot::sim {

struct SceneConfig {
  BodyParams body;
  ActuatorParams actuator;
  ContactParams contact;
  PhysicsParams physics;
  MujocoParams mujoco;
  DamageParams damage;
  double dt = 0;  // s per physics step: physics_step_seconds (core/config.h); MuJoCo compiles it into its model
};

inline SceneConfig scene_config(const Config& config) {
  return {config.body,
          config.actuator,
          config.contact,
          config.physics,
          config.mujoco,
          config.damage,
          physics_step_seconds(config)};
}

}  // namespace snakebot::sim
