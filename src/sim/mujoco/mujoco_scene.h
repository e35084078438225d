#pragma once
// The scene (sim/scene.h) in MuJoCo 2.2 (physics.engine = "mujoco"; docs/MODEL.md "MuJoCo"): the body and
// obstacles of sim/mujoco/mjcf.h, one mjData stepped against a shared model (sim/mujoco/mujoco_model.h).
//
// The servo. ODE's AMotor is a velocity constraint: within one step it reaches the commanded velocity if a
// torque of at most max_force can. MuJoCo has no such constraint, so each hinge's motor torque is computed
// at every MuJoCo step as servo_gain * (commanded - actual velocity), clamped to +-max_force: a stiff
// velocity loop, integrated explicitly. It is stable while servo_gain * step / I < 2 for the smallest
// inertia I a hinge moves (an end sphere about its joint: 1.4 m R^2 = 0.056), hence the short MuJoCo step
// (mujoco.inner_steps per physics sub-step). The command itself is the trial's servo, refreshed at every
// physics sub-step in either engine (sim/trial.cpp).
#include <memory>
#include <vector>

#include "sim/mujoco/mujoco_model.h"
#include "sim/scene.h"
#include "sim/scene_config.h"

namespace snakebot::sim::mujoco {

class MujocoScene final : public Scene {
 public:
  // `obstacles`: the world's obstacles at the trial's start (sim/settle.h).
  MujocoScene(const SceneConfig& config, const std::vector<Obstacle>& obstacles);

  int segments() const override { return static_cast<int>(segment_body_.size()); }
  double angle_h(int j) const override { return data_->qpos[qpos_[2 * j]]; }
  double angle_v(int j) const override { return data_->qpos[qpos_[2 * j + 1]]; }
  void set_velocity(int j, double vel_h, double vel_v) override {
    command_[2 * j] = vel_h;
    command_[2 * j + 1] = vel_v;
  }
  bool joint_powered(int j) const override { return powered_[j] != 0; }
  void step(double dt) override;
  bool supported(int segment) const override { return supported_[segment] != 0; }
  Vec3 position(int segment) const override;
  Quat orientation(int segment) const override;
  Vec3 linear_velocity(int segment) const override;
  Vec3 angular_velocity(int segment) const override;
  std::vector<Obstacle> obstacles() const override;
  std::vector<ObstaclePose> dynamic_poses() const override;

  const mjModel& model() const { return *model_; }

 private:
  void apply_servo();
  void collect_support();
  void refresh();  // positions and velocities of the current state (mj_step leaves them one step behind)

  std::shared_ptr<const mjModel> model_;
  DataPtr data_;
  int inner_steps_;
  double gain_, max_force_;
  bool velocity_actuators_ = false;         // mujoco.servo = "actuator": ctrl is the commanded velocity
  bool constraint_servo_ = false;           // mujoco.servo = "constraint": a bounded velocity constraint
  std::vector<int> command_of_dof_;         // per degree of freedom: index into command_, or -1
  std::vector<int> segment_body_;           // per segment: body id
  std::vector<int> geom_segment_;           // per geom: segment index, or -1 (ground, obstacles)
  std::vector<int> qpos_, dof_, actuator_;  // per joint j: [2j] the h hinge, [2j+1] the v hinge
  std::vector<double> command_;             // per hinge: the commanded velocity
  std::vector<char> powered_;               // per joint
  std::vector<char> supported_;             // per segment, during the last step
  std::vector<Obstacle> obstacles_;         // as built (static ones stay so)
  std::vector<int> obstacle_body_;          // per obstacle: body id of a dynamic one, -1 for static
};

// Where the dynamic obstacles come to rest after `seconds` of physics with the body held still in its rest
// pose (sim/settle.h): every obstacle, the dynamic ones at their settled poses.
std::vector<Obstacle> settle_obstacles(const SceneConfig& config, const std::vector<Obstacle>& obstacles,
                                       double seconds);

}  // namespace snakebot::sim::mujoco
