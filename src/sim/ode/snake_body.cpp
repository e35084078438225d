#include "sim/ode/snake_body.h"

#include <cmath>

#include "sim/joint_stops.h"

namespace snakebot::sim::ode {

SnakeBody::SnakeBody(World& world, const BodyParams& b, const ActuatorParams& a) {
  const double r = b.radius;
  const double stop = stop_radians(a);
  world.resize_segments(b.segments);
  // All bodies are placed in the rest pose before any joint is created: joint zero angles are fixed then.
  for (int i = 0; i < b.segments; ++i) {
    dBodyID body = dBodyCreate(world.world());
    dBodySetPosition(body, 0, i * 2 * r, r);
    dMass m;
    dMassSetSphereTotal(&m, b.segment_mass, r);
    dBodySetMass(body, &m);
    dGeomID geom = dCreateSphere(world.space(), r);
    dGeomSetBody(geom, body);
    World::tag_segment(geom, i);
    spheres_.push_back(body);
    total_mass_ += b.segment_mass;
  }
  for (int j = 0; j + 1 < b.segments; ++j) {
    dJointID u = dJointCreateUniversal(world.world(), nullptr);
    dJointAttach(u, spheres_[j], spheres_[j + 1]);
    dJointSetUniversalAnchor(u, 0, (2 * j + 1) * r, r);
    dJointSetUniversalAxis1(u, 1, 0, 0);
    dJointSetUniversalAxis2(u, 0, 0, 1);
    dJointSetUniversalParam(u, dParamLoStop, -stop);
    dJointSetUniversalParam(u, dParamHiStop, stop);
    dJointSetUniversalParam(u, dParamLoStop2, -stop);
    dJointSetUniversalParam(u, dParamHiStop2, stop);
    joints_.push_back(u);

    // dAMotorEuler: only axes 0 (on body 1) and 2 (on body 2) are set; ODE derives axis 1.
    // Axis 2's parameters are the "...3" ones (PHYSICS-NOTES).
    dJointID m = dJointCreateAMotor(world.world(), nullptr);
    dJointAttach(m, spheres_[j], spheres_[j + 1]);
    dJointSetAMotorMode(m, dAMotorEuler);
    dJointSetAMotorAxis(m, 0, 1, 1, 0, 0);
    dJointSetAMotorAxis(m, 2, 2, 0, 0, 1);
    dJointSetAMotorParam(m, dParamFMax, a.max_force);
    dJointSetAMotorParam(m, dParamFMax3, a.max_force);
    dJointSetAMotorParam(m, dParamVel, 0);
    dJointSetAMotorParam(m, dParamVel3, 0);
    motors_.push_back(m);
  }
}

double SnakeBody::angle_h(int j) const { return dJointGetUniversalAngle1(joints_[j]); }
double SnakeBody::angle_v(int j) const { return dJointGetUniversalAngle2(joints_[j]); }

void SnakeBody::set_velocity(int j, double vel_h, double vel_v) {
  if (!frozen_.empty() && frozen_[j]) vel_h = vel_v = 0;
  dJointSetAMotorParam(motors_[j], dParamVel, vel_h);
  dJointSetAMotorParam(motors_[j], dParamVel3, vel_v);
}

void SnakeBody::disable_joint(int j) {
  dJointSetAMotorParam(motors_[j], dParamFMax, 0);
  dJointSetAMotorParam(motors_[j], dParamFMax3, 0);
}

void SnakeBody::freeze_joint(int j) {
  if (frozen_.empty()) frozen_.assign(motors_.size(), 0);
  frozen_[j] = 1;
  dJointSetAMotorParam(motors_[j], dParamVel, 0);
  dJointSetAMotorParam(motors_[j], dParamVel3, 0);
  dJointSetAMotorParam(motors_[j], dParamFMax, dInfinity);
  dJointSetAMotorParam(motors_[j], dParamFMax3, dInfinity);
}

bool SnakeBody::joint_powered(int j) const {
  if (!frozen_.empty() && frozen_[j]) return false;
  return dJointGetAMotorParam(motors_[j], dParamFMax) > 0 || dJointGetAMotorParam(motors_[j], dParamFMax3) > 0;
}

void SnakeBody::hold(bool held) {
  for (dBodyID b : spheres_) {
    if (held) {
      dBodySetKinematic(b);
    } else {
      dBodySetDynamic(b);  // restores the mass set at creation
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
    }
  }
}

}  // namespace snakebot::sim::ode
