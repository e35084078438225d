#include "sim/trial.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "sim/ode_runtime.h"
#include "sim/scene.h"

namespace snakebot::sim {
namespace {

Vec3 centre_of_mass(const SnakeBody& body) {
  // All segments have the same mass, so the centre of mass is the mean of their centres.
  Vec3 c{0, 0, 0};
  for (int i = 0; i < body.segments(); ++i) {
    const dReal* p = dBodyGetPosition(body.sphere(i));
    for (int k = 0; k < 3; ++k) c[k] += p[k];
  }
  for (auto& x : c) x /= body.segments();
  return c;
}

// Whole-body checks after a physics step; returns a flag name or nullptr.
const char* check_state(const SnakeBody& body, double max_speed) {
  for (int i = 0; i < body.segments(); ++i) {
    const dReal* p = dBodyGetPosition(body.sphere(i));
    const dReal* v = dBodyGetLinearVel(body.sphere(i));
    const dReal* w = dBodyGetAngularVel(body.sphere(i));
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k])) return "nonfinite";
    if (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) > max_speed) return "explosion";
  }
  return nullptr;
}

void emit_frame(FrameSink* sink, int step, const Scene& scene, const std::vector<char>& touched) {
  if (!sink) return;
  const SnakeBody& body = scene.body();
  Frame f;
  f.step = step;
  for (int i = 0; i < body.segments(); ++i) {
    const dReal* p = dBodyGetPosition(body.sphere(i));
    const dReal* q = dBodyGetQuaternion(body.sphere(i));
    f.position.push_back({p[0], p[1], p[2]});
    f.orientation.push_back({q[0], q[1], q[2], q[3]});
    f.ground_contact.push_back(touched[i] != 0);
  }
  f.com = centre_of_mass(body);
  f.obstacles = scene.world().dynamic_poses();
  sink->frame(f);
}

void add_flag(TrialResult& r, const std::string& flag) {
  if (std::find(r.flags.begin(), r.flags.end(), flag) == r.flags.end()) r.flags.push_back(flag);
}

}  // namespace

TrialResult run_trial(const Config& config, Controller& controller, FrameSink* sink, TrialOptions options) {
  TrialResult result;
  std::unique_ptr<Scene> scene;
  try {
    scene = std::make_unique<Scene>(config);  // settling boxes steps the physics too
  } catch (const OdeFailure&) {
    add_flag(result, "nonfinite");
    result.valid = false;
    return result;
  }
  World& world = scene->world();
  SnakeBody& body = scene->body();

  const int joints = body.joints();
  const double stop = config.actuator.stop_deg * std::numbers::pi / 180.0;
  const double gain = config.actuator.gain, max_speed = config.actuator.max_speed;
  const int substeps = config.physics.substeps;
  const double dt = config.trial.control_dt() / substeps;
  const double diameter = 2 * config.body.radius;

  std::vector<double> want_h(joints), want_v(joints);
  std::vector<char> touched(body.segments(), 1);
  result.com_start = centre_of_mass(body);
  if (sink) sink->obstacles(world.obstacles());
  emit_frame(sink, 0, *scene, touched);

  // Launch (docs/MODEL.md "Validity"): no segment supported for longer than max_airborne_s, or the centre
  // of mass risen above its start by more than max_com_rise.
  const double max_rise = config.validity.max_com_rise_diameters * diameter;
  double airborne = 0;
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
      for (int j = 0; j < joints; ++j) {
        want_h[j] = std::clamp(want_h[j], -stop, stop);
        want_v[j] = std::clamp(want_v[j], -stop, stop);
      }
      std::fill(touched.begin(), touched.end(), 0);
      for (int s = 0; s < substeps && !done(); ++s) {
        // The servo (velocity proportional to the angle error, Fig. 2 lines 21-24) runs at the physics
        // rate, as a real servo's inner loop would; its torque is bounded by max_force.
        for (int j = 0; j < joints; ++j) {
          double vh = std::clamp(gain * (want_h[j] - body.angle_h(j)), -max_speed, max_speed);
          double vv = std::clamp(gain * (want_v[j] - body.angle_v(j)), -max_speed, max_speed);
          body.set_velocity(j, vh, vv);
        }
        world.step(dt);  // Fig. 2 lines 28-32: dSpaceCollide + dWorldStep
        if (const char* flag = check_state(body, config.validity.max_segment_speed)) {
          fail(flag);
          break;
        }
        for (int i = 0; i < body.segments(); ++i) touched[i] |= world.supported(i);
        if (failure) continue;  // launched, running on for the record: the figures stay frozen
        airborne = world.any_supported() ? 0 : airborne + dt;
        result.max_airborne_s = std::max(result.max_airborne_s, airborne);
        result.max_com_rise = std::max(result.max_com_rise, centre_of_mass(body)[2] - result.com_start[2]);
        if (options.judge_launch &&
            (result.max_airborne_s > config.validity.max_airborne_s || result.max_com_rise > max_rise)) {
          failure = "launch";
          at_launch = Snapshot{centre_of_mass(body), dBodyGetPosition(body.sphere(body.segments() - 1))[2]};
        }
      }
      if (broken) break;
      if (!failure) ++steps_run;
      emit_frame(sink, t + 1, *scene, touched);
    }
  } catch (const OdeFailure&) {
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
    result.com_end = centre_of_mass(body);
    result.head_height_final = dBodyGetPosition(body.sphere(body.segments() - 1))[2];
  }
  const double dx = result.com_end[0] - result.com_start[0], dy = result.com_end[1] - result.com_start[1];
  result.distance = std::hypot(dx, dy);
  // A launched trial stopped early: its figures cover the control steps it completed (for the record only;
  // it scores 0).
  result.velocity = result.distance / (std::max(1, at_launch ? steps_run : config.trial.steps) * config.trial.control_dt());
  result.heading_deg = result.distance > 1e-9 ? std::atan2(std::abs(dx), std::abs(dy)) * 180.0 / std::numbers::pi : 0;
  return result;
}

}  // namespace snakebot::sim
