#pragma once
// The trial of seed Fig. 2: 180 control steps at 20 Hz; at each, every joint's desired angles come from the
// controller, the servos follow them, and the physics is sub-stepped. It runs in the world and with the
// damage of the config (sim::Scene) and measures the centre of mass. It returns what it measured; the
// fitness is the task's (gp::Score, tasks::scored_trial, docs/TASKS.md).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/obstacle.h"
#include "sim/trial_config.h"

namespace snakebot::sim {

// One control step of a recorded trial (for replay, figures and the tasks).
struct Frame {
  int step = 0;                      // control step index, 0 .. steps (the last is the final state)
  std::vector<Vec3> position;        // every segment's centre
  std::vector<Quat> orientation;     // every segment's orientation
  std::vector<bool> ground_contact;  // per segment: touching the ground or an obstacle during this step
  Vec3 com{};                        // centre of mass
  // Every joint's angles (radians) about its horizontal and vertical actuator's axis (Scene::angle_h/v).
  std::vector<double> angle_h, angle_v;
  // The dynamic obstacles' poses, in the order of the dynamic entries of FrameSink::obstacles (empty in
  // worlds without dynamic boxes).
  std::vector<ObstaclePose> obstacles;
};

// Receives the world's obstacles once, then the state of the body before the first control step and
// after every control step.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Called once before frame 0 with every obstacle of the world (static and dynamic, the latter at their
  // settled start pose), in the order the per-frame poses of the dynamic ones use. Empty in the flat world.
  virtual void obstacles(const std::vector<Obstacle>& /*all*/) {}
  virtual void frame(const Frame& f) = 0;
};

struct TrialResult {
  double distance = 0;     // horizontal (XY) displacement of the centre of mass over the trial
  double velocity = 0;     // distance / trial duration (units/s)
  double heading_deg = 0;  // angle of the displacement to the initial long axis (Y): 90 = sidewinding
  // false when the trial broke a validity rule (docs/MODEL.md "Validity"); flags names the first rule it
  // broke: "launch", "nonfinite" or "explosion". A launched trial's figures (distance, heading, ...) cover
  // the trial up to the launch; a non-finite or exploded one has none (0). The tasks add the flags of the
  // trials they judge it by ("flat:launch", "confirm:...", tasks/evaluate.h).
  bool valid = true;
  std::vector<std::string> flags;
  Vec3 com_start{}, com_end{};
  double max_com_rise = 0;          // highest centre-of-mass rise above its start (units)
  double max_airborne_s = 0;        // longest time with no segment touching any support (s)
  double head_height_final = 0;     // height of the last segment (the head) at the end
  long long nonfinite_outputs = 0;  // controller outputs that were NaN/inf and replaced by 0
};

struct TrialOptions {
  // A trial stops at the physics step that decided it invalid (a launch, a non-finite state, an
  // explosion): invalid, it scores 0 whatever follows. to_full_length runs a launched trial on to its last
  // step (the sink sees every frame, for a replay); its result is the same, bit for bit.
  bool to_full_length = false;
  // false: the launch rule is not applied (tasks::scored_trial judges it on flat ground instead, in the
  // obstacle worlds; config validity.launch_world).
  bool judge_launch = true;
};

// The launch rule's airborne bound in sub-steps: the most consecutive physics steps of `dt` that a trial
// may spend with no segment supported before it exceeds `max_airborne_s` (docs/MODEL.md "Validity"). It is
// counted in whole sub-steps because a sum of dt drifts: 20 steps of 0.0025 s add up to a hair over 0.05 s,
// which made one control step airborne a launch at 20 or 40 sub-steps but not at 5 or 10.
int airborne_substeps_allowed(double max_airborne_s, double dt);

// Whether a trial's measured flights or rise exceed the launch rule's bounds, whether or not the trial
// judged them (TrialOptions::judge_launch): for the callers that judge a launch by a trial of their own
// (tasks/evaluate.h).
bool exceeds_launch_bounds(const TrialConfig& config, const TrialResult& r);

class Scene;

// The trial of `config` one control step at a time, for a caller that decides each step's desired angles as
// it goes (the Python environment, python/). run_trial is a loop over it, so both are one trial: the same
// desired angles give the same result, bit for bit.
class TrialStepper {
 public:
  // Builds the scene (settling a world's boxes) and shows the sink the obstacles and frame 0. A scene whose
  // physics failed while settling leaves the trial done at once, invalid ("nonfinite").
  TrialStepper(const TrialConfig& config, FrameSink* sink = nullptr, TrialOptions options = {});
  ~TrialStepper();
  TrialStepper(const TrialStepper&) = delete;
  TrialStepper& operator=(const TrialStepper&) = delete;

  // Over: every control step run, or decided invalid (the physics broken, or launched without
  // options.to_full_length).
  bool done() const;
  int steps_taken() const;  // control steps started so far (the frame last shown to the sink)
  int joints() const;
  // One control step with these desired angles (joints() each), clamped to the stops (Fig. 2 lines 16-25).
  // A non-finite angle ends the trial invalid ("nonfinite") without reaching the physics. Not after done().
  void step(std::span<const double> h, std::span<const double> v);
  // The trial's result as if it ended now; once done(), what run_trial returns.
  TrialResult result() const;
  // The body and its world (null when building it failed): read, for what the caller observes.
  const Scene* scene() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The trial of `config` (a Config converts: sim/trial_config.h). Beneath it each part gets only its own: the
// world's layout its section and the body (sim/worlds/layout.h), the engines the SceneConfig
// (sim/scene_config.h), ode::World its physics and contact sections.
TrialResult run_trial(const TrialConfig& config, Controller& controller, FrameSink* sink = nullptr,
                      TrialOptions options = {});

}  // namespace snakebot::sim
