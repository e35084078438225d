#include "sim/world.h"

#include <atomic>
#include <chrono>
#include <cstdint>

#include "sim/ode_runtime.h"

namespace snakebot::sim {
namespace {

// Geom user data: segment index + 1 for segments, 0 (the default) for ground and obstacles.
int segment_of(dGeomID g) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(g))) - 1; }

std::atomic<long long> g_ode_ns{0};

}  // namespace

long long ode_time_ns() { return g_ode_ns.load(std::memory_order_relaxed); }

World::World(const Config& config)
    : contact_(config.contact), quick_(config.physics.solver == "quick"), scratch_(config.contact.max_contacts) {
  ensure_ode_ready();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -config.physics.gravity);
  // Joints copy ERP/CFM when they are created, so these must be set first (PHYSICS-NOTES).
  dWorldSetERP(world_, config.physics.erp);
  dWorldSetCFM(world_, config.physics.cfm);
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  // A simple space: the body has 15 geoms; its pair order is the creation order, so it is deterministic.
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  ground_ = dCreatePlane(space_, 0, 0, 1, 0);
}

World::~World() {
  if (poisoned_) return;
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms in it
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

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide_pair(a, b); }

void World::collide_pair(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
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
    dJointID j = dJointCreateContact(world_, contacts_, &c);
    dJointAttach(j, ba, bb);
  }
}

void World::step(double dt) {
  std::fill(supported_.begin(), supported_.end(), 0);
  contact_erp_ = spring_erp(dt, contact_.stiffness, contact_.damping);
  contact_cfm_ = spring_cfm(dt, contact_.stiffness, contact_.damping);
  auto start = std::chrono::steady_clock::now();
  try {
    dSpaceCollide(space_, this, &World::near_callback);
    if (quick_)
      dWorldQuickStep(world_, dt);
    else
      dWorldStep(world_, dt);
  } catch (const OdeFailure&) {
    poisoned_ = true;
    throw;
  }
  dJointGroupEmpty(contacts_);
  g_ode_ns.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count(),
                     std::memory_order_relaxed);
}

}  // namespace snakebot::sim
