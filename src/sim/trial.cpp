#include "sim/trial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "sim/joint_stops.h"
#include "sim/scene.h"

namespace snakebot::sim {
namespace {

Vec3 centre_of_mass(const Scene& body) {
  // All segments have the same mass, so the centre of mass is the mean of their centres.
  Vec3 c{0, 0, 0};
  for (int i = 0; i < body.segments(); ++i) {
    const Vec3 p = body.position(i);
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  }
  for (auto& x : c) x /= body.segments();
  return c;
}

// Whole-body checks after a physics step; returns a flag name or nullptr.
const char* check_state(const Scene& body, double max_speed) {
  for (int i = 0; i < body.segments(); ++i) {
    const Vec3 p = body.position(i), v = body.linear_velocity(i), w = body.angular_velocity(i);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k])) return "nonfinite";
    if (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) > max_speed) return "explosion";
  }
  return nullptr;
}

void emit_frame(FrameSink* sink, int step, const Scene& scene, const std::vector<char>& touched) {
  if (!sink) return;
  Frame f;
  f.step = step;
  for (int i = 0; i < scene.segments(); ++i) {
    f.position.push_back(scene.position(i));
    f.orientation.push_back(scene.orientation(i));
    f.ground_contact.push_back(touched[i] != 0);
  }
  f.com = centre_of_mass(scene);
  for (int j = 0; j < scene.joints(); ++j) {
    f.angle_h.push_back(scene.angle_h(j));
    f.angle_v.push_back(scene.angle_v(j));
  }
  f.obstacles = scene.dynamic_poses();
  sink->frame(f);
}

void add_flag(TrialResult& r, const std::string& flag) {
  if (std::find(r.flags.begin(), r.flags.end(), flag) == r.flags.end()) r.flags.push_back(flag);
}

}  // namespace

int airborne_substeps_allowed(double max_airborne_s, double dt) {
  // A millionth of a sub-step absorbs the rounding of the quotient (0.05 / 0.005 = 10.000000000000002).
  const double steps = std::floor(max_airborne_s / dt + 1e-6);
  return steps >= std::numeric_limits<int>::max() ? std::numeric_limits<int>::max() : static_cast<int>(steps);
}

bool exceeds_launch_bounds(const TrialConfig& config, const TrialResult& r) {
  const double dt = config.scene.dt;
  // max_airborne_s is a whole number of sub-steps times dt: compared in sub-steps, as the trial does.
  const long long airborne = std::llround(r.max_airborne_s / dt);
  return airborne > airborne_substeps_allowed(config.validity.max_airborne_s, dt) ||
         r.max_com_rise > config.validity.max_com_rise_diameters * 2 * config.scene.body.radius;
}

struct TrialStepper::State {
  explicit State(const TrialConfig& trial) : config(trial) {}

  TrialConfig config;
  FrameSink* sink = nullptr;
  TrialOptions options;
  std::unique_ptr<Scene> scene;  // null: building it failed (the trial is over, "nonfinite")

  int joints = 0;
  double stop = 0, dt = 0, max_rise = 0;
  int airborne_allowed = 0;
  std::vector<double> want_h, want_v;
  std::vector<char> touched;
  TrialResult result;  // what is measured as the trial goes: com_start, max_com_rise, max_airborne_s

  int t = 0;         // control steps started
  int airborne = 0;  // consecutive sub-steps with no segment supported
  // The first rule the trial broke decides its flag. The physics cannot go on after a non-finite state or
  // an explosion; after a launch it can, but the result is decided (fitness 0), so by default the trial
  // ends there (docs/PERFORMANCE.md "Exact savings"). With options.to_full_length it runs on for the record,
  // its figures frozen at the launch.
  const char* failure = nullptr;
  bool broken = false;
  int steps_run = 0;  // control steps completed before the trial was decided
  struct Snapshot {
    Vec3 com;
    double head_height;
  };
  std::optional<Snapshot> at_launch;

  void fail(const char* flag) {
    if (!failure) failure = flag;
    broken = true;
  }
  // Decided: nothing that follows can change the result (unless the record is to run on).
  bool decided() const { return broken || (failure && !options.to_full_length); }

  void run_substeps() {
    Scene& body = *scene;
    const double gain = config.scene.actuator.gain, max_speed = config.scene.actuator.max_speed;
    for (int s = 0; s < config.scene.physics.substeps && !decided(); ++s) {
      // The servo (velocity proportional to the angle error, Fig. 2 lines 21-24) runs at the physics
      // rate, as a real servo's inner loop would; its torque is bounded by max_force.
      for (int j = 0; j < joints; ++j) {
        double vh = std::clamp(gain * (want_h[j] - body.angle_h(j)), -max_speed, max_speed);
        double vv = std::clamp(gain * (want_v[j] - body.angle_v(j)), -max_speed, max_speed);
        body.set_velocity(j, vh, vv);
      }
      body.step(dt);  // Fig. 2 lines 28-32: collide and step (in ODE dSpaceCollide + dWorldStep)
      if (const char* flag = check_state(body, config.validity.max_segment_speed)) {
        fail(flag);
        return;
      }
      for (int i = 0; i < body.segments(); ++i) touched[i] |= body.supported(i);
      if (failure) continue;  // launched, running on for the record: the figures stay frozen
      airborne = body.any_supported() ? 0 : airborne + 1;
      result.max_airborne_s = std::max(result.max_airborne_s, airborne * dt);
      result.max_com_rise = std::max(result.max_com_rise, centre_of_mass(body)[2] - result.com_start[2]);
      if (options.judge_launch && (airborne > airborne_allowed || result.max_com_rise > max_rise)) {
        failure = "launch";
        at_launch = Snapshot{centre_of_mass(body), body.position(body.segments() - 1)[2]};
      }
    }
  }
};

TrialStepper::TrialStepper(const TrialConfig& config, FrameSink* sink, TrialOptions options)
    : state_(std::make_unique<State>(config)) {
  State& s = *state_;
  s.sink = sink;
  s.options = options;
  try {
    s.scene = make_scene(config.world, config.scene);  // settling boxes steps the physics too
  } catch (const PhysicsFailure&) {
    s.fail("nonfinite");
    return;
  }
  const Scene& scene = *s.scene;
  s.joints = scene.joints();
  s.stop = stop_radians(config.scene.actuator);
  s.dt = config.scene.dt;
  // Launch (docs/MODEL.md "Validity"): no segment supported for longer than max_airborne_s, or the centre
  // of mass risen above its start by more than max_com_rise.
  s.max_rise = config.validity.max_com_rise_diameters * 2 * config.scene.body.radius;
  s.airborne_allowed = airborne_substeps_allowed(config.validity.max_airborne_s, s.dt);
  s.want_h.assign(s.joints, 0);
  s.want_v.assign(s.joints, 0);
  s.touched.assign(scene.segments(), 1);
  s.result.com_start = centre_of_mass(scene);
  if (sink) sink->obstacles(scene.obstacles());
  emit_frame(sink, 0, scene, s.touched);
}

TrialStepper::~TrialStepper() = default;

bool TrialStepper::done() const { return state_->decided() || state_->t >= state_->config.trial.steps; }
int TrialStepper::steps_taken() const { return state_->t; }
int TrialStepper::joints() const { return state_->joints; }
const Scene* TrialStepper::scene() const { return state_->scene.get(); }

void TrialStepper::step(std::span<const double> h, std::span<const double> v) {
  State& s = *state_;
  if (done()) throw std::logic_error("TrialStepper::step: the trial is over");
  if (h.size() != static_cast<std::size_t>(s.joints) || v.size() != static_cast<std::size_t>(s.joints))
    throw std::logic_error("TrialStepper::step: one desired angle per joint and actuator");
  const int t = s.t++;
  std::copy(h.begin(), h.end(), s.want_h.begin());
  std::copy(v.begin(), v.end(), s.want_v.begin());
  for (int j = 0; j < s.joints; ++j)
    if (!std::isfinite(s.want_h[j]) || !std::isfinite(s.want_v[j])) s.fail("nonfinite");  // never fed to ODE
  if (s.broken) return;
  // Fig. 2 lines 16-25: beyond the stops the desired angles are clamped.
  clamp_to_stops(s.want_h, s.stop);
  clamp_to_stops(s.want_v, s.stop);
  std::fill(s.touched.begin(), s.touched.end(), 0);
  try {
    s.run_substeps();
  } catch (const PhysicsFailure&) {
    s.fail("nonfinite");
  }
  if (s.broken) return;
  if (!s.failure) ++s.steps_run;
  emit_frame(s.sink, t + 1, *s.scene, s.touched);
}

TrialResult TrialStepper::result() const {
  const State& s = *state_;
  TrialResult result = s.result;
  if (s.failure) {
    add_flag(result, s.failure);
    result.valid = false;
  }
  if (s.at_launch) {
    result.com_end = s.at_launch->com;
    result.head_height_final = s.at_launch->head_height;
  } else if (s.failure) {
    return result;  // distances of a broken simulation mean nothing: they stay 0
  } else {
    result.com_end = centre_of_mass(*s.scene);
    result.head_height_final = s.scene->position(s.scene->segments() - 1)[2];
  }
  const double dx = result.com_end[0] - result.com_start[0], dy = result.com_end[1] - result.com_start[1];
  result.distance = std::hypot(dx, dy);
  // Over the control steps completed before the trial was decided: all of them for a valid trial; a launched
  // trial stopped early covers those it completed (for the record only; it scores 0).
  result.velocity = result.distance / (std::max(1, s.steps_run) * s.config.trial.control_dt());
  result.heading_deg = result.distance > 1e-9 ? std::atan2(std::abs(dx), std::abs(dy)) * 180.0 / std::numbers::pi : 0;
  return result;
}

TrialResult run_trial(const TrialConfig& config, Controller& controller, FrameSink* sink, TrialOptions options) {
  TrialStepper trial(config, sink, options);
  std::vector<double> want_h(trial.joints()), want_v(trial.joints());
  while (!trial.done()) {
    // Fig. 2 lines 16-25: the genome gives the desired angles at 20 Hz.
    controller.desired_angles(trial.steps_taken(), want_h, want_v);
    trial.step(want_h, want_v);
  }
  return trial.result();
}

}  // namespace snakebot::sim
