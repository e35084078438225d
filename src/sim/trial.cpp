#include "sim/trial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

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

bool exceeds_launch_bounds(const Config& config, const TrialResult& r) {
  const double dt = config.trial.control_dt() / config.physics.substeps;
  // max_airborne_s is a whole number of sub-steps times dt: compared in sub-steps, as the trial does.
  const long long airborne = std::llround(r.max_airborne_s / dt);
  return airborne > airborne_substeps_allowed(config.validity.max_airborne_s, dt) ||
         r.max_com_rise > config.validity.max_com_rise_diameters * 2 * config.body.radius;
}

TrialResult run_trial(const Config& config, Controller& controller, FrameSink* sink, TrialOptions options) {
  TrialResult result;
  std::unique_ptr<Scene> built;
  try {
    built = make_scene(config);  // settling boxes steps the physics too
  } catch (const PhysicsFailure&) {
    add_flag(result, "nonfinite");
    result.valid = false;
    return result;
  }
  Scene& scene = *built;

  const int joints = scene.joints();
  const double stop = stop_radians(config.actuator);
  const double gain = config.actuator.gain, max_speed = config.actuator.max_speed;
  const int substeps = config.physics.substeps;
  const double dt = config.trial.control_dt() / substeps;
  const double diameter = 2 * config.body.radius;

  std::vector<double> want_h(joints), want_v(joints);
  std::vector<char> touched(scene.segments(), 1);
  result.com_start = centre_of_mass(scene);
  if (sink) sink->obstacles(scene.obstacles());
  emit_frame(sink, 0, scene, touched);

  // Launch (docs/MODEL.md "Validity"): no segment supported for longer than max_airborne_s, or the centre
  // of mass risen above its start by more than max_com_rise.
  const double max_rise = config.validity.max_com_rise_diameters * diameter;
  const int airborne_allowed = airborne_substeps_allowed(config.validity.max_airborne_s, dt);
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
  const auto fail = [&](const char* flag) {
    if (!failure) failure = flag;
    broken = true;
  };
  const auto done = [&] { return broken || (failure && !options.to_full_length); };
  try {
    for (int t = 0; t < config.trial.steps && !done(); ++t) {
      // Fig. 2 lines 16-25: the genome gives the desired angles at 20 Hz; beyond the stops they are clamped.
      controller.desired_angles(t, want_h, want_v);
      for (int j = 0; j < joints; ++j)
        if (!std::isfinite(want_h[j]) || !std::isfinite(want_v[j])) fail("nonfinite");  // never fed to ODE
      if (broken) break;
      clamp_to_stops(want_h, stop);
      clamp_to_stops(want_v, stop);
      std::fill(touched.begin(), touched.end(), 0);
      for (int s = 0; s < substeps && !done(); ++s) {
        // The servo (velocity proportional to the angle error, Fig. 2 lines 21-24) runs at the physics
        // rate, as a real servo's inner loop would; its torque is bounded by max_force.
        for (int j = 0; j < joints; ++j) {
          double vh = std::clamp(gain * (want_h[j] - scene.angle_h(j)), -max_speed, max_speed);
          double vv = std::clamp(gain * (want_v[j] - scene.angle_v(j)), -max_speed, max_speed);
          scene.set_velocity(j, vh, vv);
        }
        scene.step(dt);  // Fig. 2 lines 28-32: collide and step (in ODE dSpaceCollide + dWorldStep)
        if (const char* flag = check_state(scene, config.validity.max_segment_speed)) {
          fail(flag);
          break;
        }
        for (int i = 0; i < scene.segments(); ++i) touched[i] |= scene.supported(i);
        if (failure) continue;  // launched, running on for the record: the figures stay frozen
        airborne = scene.any_supported() ? 0 : airborne + 1;
        result.max_airborne_s = std::max(result.max_airborne_s, airborne * dt);
        result.max_com_rise = std::max(result.max_com_rise, centre_of_mass(scene)[2] - result.com_start[2]);
        if (options.judge_launch && (airborne > airborne_allowed || result.max_com_rise > max_rise)) {
          failure = "launch";
          at_launch = Snapshot{centre_of_mass(scene), scene.position(scene.segments() - 1)[2]};
        }
      }
      if (broken) break;
      if (!failure) ++steps_run;
      emit_frame(sink, t + 1, scene, touched);
    }
  } catch (const PhysicsFailure&) {
    fail("nonfinite");
  }

  if (failure) {
    add_flag(result, failure);
    result.valid = false;
  }
  if (at_launch) {
    result.com_end = at_launch->com;
    result.head_height_final = at_launch->head_height;
  } else if (failure) {
    return result;  // distances of a broken simulation mean nothing: they stay 0
  } else {
    result.com_end = centre_of_mass(scene);
    result.head_height_final = scene.position(scene.segments() - 1)[2];
  }
  const double dx = result.com_end[0] - result.com_start[0], dy = result.com_end[1] - result.com_start[1];
  result.distance = std::hypot(dx, dy);
  // A launched trial stopped early: its figures cover the control steps it completed (for the record only;
  // it scores 0).
  result.velocity =
      result.distance / (std::max(1, at_launch ? steps_run : config.trial.steps) * config.trial.control_dt());
  result.heading_deg = result.distance > 1e-9 ? std::atan2(std::abs(dx), std::abs(dy)) * 180.0 / std::numbers::pi : 0;
  return result;
}

}  // namespace snakebot::sim
