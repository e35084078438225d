#include "sim/ode/world.h"

#include <cstdint>
#include <mutex>
#include <vector>

#include "sim/ode/ode_runtime.h"

namespace snakebot::sim::ode {
namespace {

// Geom user data: segment index + 1 for segments, 0 (the default) for ground and obstacles.
int segment_of(dGeomID g) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(g))) - 1; }

// A dynamic box slower than this for kSleepSteps physics steps goes to sleep.
constexpr double kSleepSpeed = 0.05;  // units/s
constexpr double kSleepSpin = 0.2;    // rad/s
constexpr int kSleepSteps = 20;

}  // namespace

World::World(const PhysicsParams& physics, const ContactParams& contact, double radius)
    : contact_(contact),
      rolling_rho_(contact.rolling_resistance * radius),
      quick_(physics.solver == OdeSolver::Quick),
      scratch_(contact.max_contacts) {
  ensure_ode_ready();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -physics.gravity);
  // Joints copy ERP/CFM when they are created, so these must be set first (PHYSICS-NOTES).
  dWorldSetERP(world_, physics.erp);
  dWorldSetCFM(world_, physics.cfm);
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  // A simple space: the body has 15 geoms; its pair order is the creation order, so it is deterministic.
  space_ = dSimpleSpaceCreate(nullptr);
  statics_ = dHashSpaceCreate(nullptr);
  dynamics_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  ground_ = dCreatePlane(space_, 0, 0, 1, 0);
}

namespace {

// ODE's destructors assert on a world whose step failed (a non-finite state inside ODE, rare), so such a
// world is never destroyed. Its handles are kept here, reachable, for the rest of the process: memory
// that is deliberately kept is not a leak, and LeakSanitizer (docs/HARDENING.md) reports only the others.
struct PoisonedWorld {
  dWorldID world;
  dSpaceID spaces[3];
  dJointGroupID contacts;
  dThreadingImplementationID threading;
};
std::mutex g_poisoned_mutex;
std::vector<PoisonedWorld>* g_poisoned = new std::vector<PoisonedWorld>;  // never freed, on purpose

}  // namespace

World::~World() {
  if (poisoned_) {
    const std::lock_guard<std::mutex> lock(g_poisoned_mutex);
    g_poisoned->push_back({world_, {space_, statics_, dynamics_}, contacts_, threading_});
    return;
  }
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms in it
  dSpaceDestroy(statics_);
  dSpaceDestroy(dynamics_);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

void World::tag_segment(dGeomID geom, int index) {
  dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::intptr_t>(index + 1)));
}

bool World::any_supported() const {
  for (char s : supported_)
    if (s) return true;
  return false;
}

void World::add_obstacle(const Obstacle& box) {
  dGeomID g = dCreateBox(box.dynamic ? dynamics_ : statics_, box.size[0], box.size[1], box.size[2]);
  dQuaternion q = {box.orientation[0], box.orientation[1], box.orientation[2], box.orientation[3]};
  if (box.dynamic) {
    dBodyID b = dBodyCreate(world_);
    dMass m;
    dMassSetBoxTotal(&m, box.mass, box.size[0], box.size[1], box.size[2]);
    dBodySetMass(b, &m);
    // A box at rest sleeps (ODE's auto-disable) until something awake touches it: a resting pile then
    // costs nothing, and only the boxes the body disturbs enter the solver. ODE's default thresholds
    // (0.01 units/s, 0.01 rad/s) are below the millimetre-per-second jitter of the exact solver's
    // redundant contacts in a stack, which would keep every pile awake for ever.
    dBodySetAutoDisableFlag(b, 1);
    dBodySetAutoDisableLinearThreshold(b, kSleepSpeed);
    dBodySetAutoDisableAngularThreshold(b, kSleepSpin);
    dBodySetAutoDisableSteps(b, kSleepSteps);
    dGeomSetBody(g, b);
  }
  // With a body attached these set the body's pose.
  dGeomSetPosition(g, box.position[0], box.position[1], box.position[2]);
  dGeomSetQuaternion(g, q);
  obstacles_.push_back(g);
}

std::vector<Obstacle> World::obstacles() const {
  std::vector<Obstacle> out;
  for (dGeomID g : obstacles_) {
    Obstacle o;
    dVector3 size;
    dGeomBoxGetLengths(g, size);
    const dReal* p = dGeomGetPosition(g);
    dQuaternion q;
    dGeomGetQuaternion(g, q);
    o.size = {size[0], size[1], size[2]};
    o.position = {p[0], p[1], p[2]};
    o.orientation = {q[0], q[1], q[2], q[3]};
    if (dBodyID b = dGeomGetBody(g)) {
      dMass m;
      dBodyGetMass(b, &m);
      o.dynamic = true;
      o.mass = m.mass;
    }
    out.push_back(o);
  }
  return out;
}

std::vector<ObstaclePose> World::dynamic_poses() const {
  std::vector<ObstaclePose> out;
  for (dGeomID g : obstacles_) {
    dBodyID b = dGeomGetBody(g);
    if (!b) continue;
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    out.push_back({{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}});
  }
  return out;
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide_pair(a, b); }

void World::collide_all() {
  dSpaceCollide(space_, this, &World::near_callback);
  // Empty spaces are skipped: the flat world then collides exactly as it did before obstacles existed.
  const bool statics = dSpaceGetNumGeoms(statics_) > 0, dynamics = dSpaceGetNumGeoms(dynamics_) > 0;
  auto* body = reinterpret_cast<dGeomID>(space_);
  if (statics) dSpaceCollide2(body, reinterpret_cast<dGeomID>(statics_), this, &World::near_callback);
  if (dynamics) {
    dSpaceCollide2(body, reinterpret_cast<dGeomID>(dynamics_), this, &World::near_callback);
    dSpaceCollide(dynamics_, this, &World::near_callback);
    if (statics)
      dSpaceCollide2(reinterpret_cast<dGeomID>(dynamics_), reinterpret_cast<dGeomID>(statics_), this,
                     &World::near_callback);
  }
}

void World::collide_pair(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  // Nothing awake on either side (the ground, static boxes, sleeping boxes): no contact to solve. ODE
  // wakes a sleeping box when a contact joins it to an awake body, so such pairs are still found.
  if ((!ba || !dBodyIsEnabled(ba)) && (!bb || !dBodyIsEnabled(bb))) return;
  // Neighbouring segments share a joint and overlap at rest: they must not collide (Table 2 body).
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  int n = dCollide(a, b, static_cast<int>(scratch_.size()), &scratch_[0].geom, sizeof(dContact));
  if (n == 0) return;
  int sa = segment_of(a), sb = segment_of(b);
  // Support = touching anything that is not another segment.
  if (sa >= 0 && sb < 0) supported_[sa] = 1;
  if (sb >= 0 && sa < 0) supported_[sb] = 1;
  for (int i = 0; i < n; ++i) {
    dContact& c = scratch_[i];
    // Coulomb friction with mu as a coefficient needs dContactApprox1 (PHYSICS-NOTES).
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = contact_.mu;
    c.surface.soft_erp = contact_erp_;
    c.surface.soft_cfm = contact_cfm_;
    if (rolling_rho_ > 0) {
      // ODE bounds the rolling torque about the two tangent axes by rho x the normal force; no spin resistance.
      c.surface.mode |= dContactRolling;
      c.surface.rho = c.surface.rho2 = rolling_rho_;
      c.surface.rhoN = 0;
    }
    dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, ba, bb);
  }
}

void World::step(double dt) {
  std::fill(supported_.begin(), supported_.end(), 0);
  contact_erp_ = spring_erp(dt, contact_.stiffness, contact_.damping);
  contact_cfm_ = spring_cfm(dt, contact_.stiffness, contact_.damping);
  const PhysicsTimer timer;
  try {
    collide_all();
    if (quick_)
      dWorldQuickStep(world_, dt);
    else
      dWorldStep(world_, dt);
  } catch (const OdeFailure&) {
    poisoned_ = true;
    throw;
  }
  dJointGroupEmpty(contacts_);
}

}  // namespace snakebot::sim::ode
