#pragma once
// Where a world's obstacles are when the trial starts. Static worlds: as built (sim/worlds/layout.h).
// Worlds with dynamic boxes (boxes, burial): where the boxes come to rest after world.settle_s of physics
// at the trial's step, with the body held still (kinematic) in its rest pose, so that boxes dropped on it
// lie on it. The body does not move while held, so the trial's centre of mass starts where it would have
// after settling in place.
//
// Settling is deterministic, and costs as much as a trial, so it is done once per process for each
// configuration (keyed by the TOML form of everything it reads: the world, and the scene's body, actuator,
// contact, physics and mujoco sections and physics step; not its damage, the body is held) and shared
// between threads: every trial of a configuration starts from the very same boxes, whichever thread or
// trial settled them first. Each trial re-creates the boxes at those poses, at rest and awake.
#include <vector>

#include "core/config.h"
#include "sim/obstacle.h"
#include "sim/scene_config.h"

namespace snakebot::sim {

// The obstacles of `world` at the trial's start, settled ones from the process-wide cache.
std::vector<Obstacle> start_obstacles(const WorldParams& world, const SceneConfig& scene);

// Settles the dynamic boxes of `world` from scratch (no cache): what start_obstacles caches.
std::vector<Obstacle> settle_obstacles(const WorldParams& world, const SceneConfig& scene);

}  // namespace snakebot::sim
