#include "sim/mujoco/mujoco_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/damage_spec.h"
#include "sim/mujoco/mjcf.h"
#include "sim/physics_time.h"

namespace snakebot::sim::mujoco {
namespace {

int id_of(const mjModel& m, int type, const std::string& name) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) throw std::logic_error("MuJoCo model without " + name);
  return id;
}

DataPtr make_data(const mjModel& m) {
  DataPtr d(mj_makeData(&m));
  if (!d) throw std::logic_error("MuJoCo: mj_makeData failed");
  return d;
}

// A state MuJoCo found non-finite (and reset), or buffers that overflowed (contacts dropped): the physics
// of this trial cannot be trusted.
void check_warnings(const mjData& d) {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL})
    if (d.warning[w].number > 0) throw PhysicsFailure(fmt::format("MuJoCo warning {} in a step", w));
}

void refresh_state(const mjModel& m, mjData& d) {
  mj_kinematics(&m, &d);
  mj_comPos(&m, &d);
  mj_comVel(&m, &d);
}

}  // namespace

MujocoScene::MujocoScene(const SceneConfig& config, const std::vector<Obstacle>& obstacles)
    : inner_steps_(config.mujoco.inner_steps),
      gain_(config.mujoco.servo_gain),
      max_force_(config.actuator.max_force),
      obstacles_(obstacles) {
  const int joints = config.body.segments - 1;
  const std::vector<int> damaged = damaged_joints(config.damage.spec, joints);
  MjcfOptions options;
  options.timestep = mujoco_step_seconds(config.mujoco, config.dt);
  options.damaged = damaged;
  if (config.damage.mode == DamageMode::Frozen) options.frozen = damaged;
  model_ = compiled_model(snake_mjcf(config, obstacles, options));
  data_ = make_data(*model_);
  const mjModel& m = *model_;
  geom_segment_.assign(m.ngeom, -1);
  for (int i = 0; i < config.body.segments; ++i) {
    segment_body_.push_back(id_of(m, mjOBJ_BODY, fmt::format("seg{}", i)));
    geom_segment_[id_of(m, mjOBJ_GEOM, fmt::format("seg{}", i))] = i;
  }
  for (int j = 0; j < joints; ++j)
    for (const char* axis : {"h", "v"}) {
      const int joint = id_of(m, mjOBJ_JOINT, fmt::format("{}{}", axis, j));
      qpos_.push_back(m.jnt_qposadr[joint]);
      dof_.push_back(m.jnt_dofadr[joint]);
    }
  powered_.assign(joints, 1);
  for (int j : damaged) powered_[j] = 0;
  for (int j = 0; j < joints; ++j)
    for (const char* axis : {"h", "v"})
      actuator_.push_back(powered_[j] && config.mujoco.servo != MujocoServo::Constraint
                              ? id_of(m, mjOBJ_ACTUATOR, fmt::format("a{}{}", axis, j))
                              : -1);
  command_.assign(2 * joints, 0.0);
  velocity_actuators_ = config.mujoco.servo == MujocoServo::Actuator;
  constraint_servo_ = config.mujoco.servo == MujocoServo::Constraint;
  command_of_dof_.assign(m.nv, -1);
  for (std::size_t k = 0; k < dof_.size(); ++k)
    if (powered_[k / 2]) command_of_dof_[dof_[k]] = static_cast<int>(k);
  supported_.assign(config.body.segments, 0);
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    obstacle_body_.push_back(obstacles[k].dynamic ? id_of(m, mjOBJ_BODY, fmt::format("box{}", k)) : -1);
  refresh_state(m, *data_);
}

void MujocoScene::apply_servo() {
  mjData& d = *data_;
  if (constraint_servo_) {
    // The servo as ODE's AMotor: a velocity constraint on each powered hinge whose force is bounded by
    // max_force, solved together with contacts and stops. MuJoCo's dry-friction rows are exactly that
    // constraint with the target velocity 0 (reference acceleration -B * velocity); shifting the reference
    // by B * command makes the target the command.
    for (int i = 0; i < d.nefc; ++i) {
      if (d.efc_type[i] != mjCNSTR_FRICTION_DOF) continue;
      const int k = command_of_dof_[d.efc_id[i]];
      if (k >= 0) d.efc_aref[i] += d.efc_KBIP[4 * i + 1] * command_[k];
    }
    return;
  }
  for (std::size_t k = 0; k < command_.size(); ++k) {
    if (actuator_[k] < 0) continue;  // damaged: no actuator
    d.ctrl[actuator_[k]] = velocity_actuators_
                               ? command_[k]
                               : std::clamp(gain_ * (command_[k] - d.qvel[dof_[k]]), -max_force_, max_force_);
  }
}

void MujocoScene::collect_support() {
  const mjData& d = *data_;
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    if (c.exclude != 0) continue;
    const int a = geom_segment_[c.geom1], b = geom_segment_[c.geom2];
    // Support = touching anything that is not another segment.
    if (a >= 0 && b < 0) supported_[a] = 1;
    if (b >= 0 && a < 0) supported_[b] = 1;
  }
}

void MujocoScene::step(double dt) {
  const double expected = model_->opt.timestep * inner_steps_;
  if (std::abs(dt - expected) > 1e-9 * expected)
    throw std::logic_error(fmt::format("MuJoCo scene built for steps of {} s, stepped by {} s", expected, dt));
  std::fill(supported_.begin(), supported_.end(), 0);
  const PhysicsTimer timer;
  for (int s = 0; s < inner_steps_; ++s) {
    // mj_step in its two halves: collision, constraints and their references, then the servo, then the
    // solver and the integration; d.contact holds this step's contacts.
    mj_step1(model_.get(), data_.get());
    apply_servo();
    mj_step2(model_.get(), data_.get());
    check_warnings(*data_);
    collect_support();
  }
  refresh_state(*model_, *data_);
}

Vec3 MujocoScene::position(int i) const {
  const mjtNum* p = data_->xpos + 3 * segment_body_[i];
  return {p[0], p[1], p[2]};
}

Quat MujocoScene::orientation(int i) const {
  const mjtNum* q = data_->xquat + 4 * segment_body_[i];
  return {q[0], q[1], q[2], q[3]};
}

Vec3 MujocoScene::linear_velocity(int i) const {
  mjtNum v[6];  // angular, then linear, at the body's origin, in world coordinates
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, segment_body_[i], v, 0);
  return {v[3], v[4], v[5]};
}

Vec3 MujocoScene::angular_velocity(int i) const {
  mjtNum v[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, segment_body_[i], v, 0);
  return {v[0], v[1], v[2]};
}

std::vector<Obstacle> MujocoScene::obstacles() const {
  std::vector<Obstacle> out = obstacles_;
  const std::vector<ObstaclePose> poses = dynamic_poses();
  std::size_t next = 0;
  for (Obstacle& o : out)
    if (o.dynamic) {
      o.position = poses[next].position;
      o.orientation = poses[next].orientation;
      ++next;
    }
  return out;
}

std::vector<ObstaclePose> MujocoScene::dynamic_poses() const {
  std::vector<ObstaclePose> out;
  for (int b : obstacle_body_) {
    if (b < 0) continue;
    const mjtNum* p = data_->xpos + 3 * b;
    const mjtNum* q = data_->xquat + 4 * b;
    out.push_back({{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}});
  }
  return out;
}

std::vector<Obstacle> settle_obstacles(const SceneConfig& config, const std::vector<Obstacle>& obstacles,
                                       double seconds) {
  MjcfOptions options;
  options.timestep = mujoco_step_seconds(config.mujoco, config.dt);
  options.held = true;
  const auto model = compiled_model(snake_mjcf(config, obstacles, options));
  DataPtr data = make_data(*model);
  {
    const PhysicsTimer timer;
    for (long i = 0, n = std::lround(seconds / options.timestep); i < n; ++i) {
      mj_step(model.get(), data.get());
      check_warnings(*data);
    }
  }
  refresh_state(*model, *data);
  std::vector<Obstacle> out = obstacles;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!out[k].dynamic) continue;
    const int b = id_of(*model, mjOBJ_BODY, fmt::format("box{}", k));
    const mjtNum* p = data->xpos + 3 * b;
    const mjtNum* q = data->xquat + 4 * b;
    out[k].position = {p[0], p[1], p[2]};
    out[k].orientation = {q[0], q[1], q[2], q[3]};
  }
  return out;
}

}  // namespace snakebot::sim::mujoco
