#pragma once
// What a trial (sim/trial.h) reads of a configuration: the scene's sections and physics step
// (sim/scene_config.h), the world the scene is built in, the trial's length and control rate, and the
// validity rules. Nothing of the layers above it (genome, fitness, gp).
#include "core/config.h"
#include "sim/scene_config.h"

namespace snakebot::sim {

struct TrialConfig {
  // Implicit, so that every caller, which holds a whole Config, passes it as it is: the trial's part of it
  // is picked here, once.
  TrialConfig(const Config& config)  // NOLINT(google-explicit-constructor)
      : scene(scene_config(config)), world(config.world), trial(config.trial), validity(config.validity) {}

  SceneConfig scene;
  WorldParams world;
  TrialParams trial;
  ValidityParams validity;
};

}  // namespace snakebot::sim
