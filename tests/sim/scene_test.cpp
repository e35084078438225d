// Tests for src/sim/scene.cpp (make_scene: the engine a config names): the two physics engines behind
// sim::Scene, ODE (src/sim/ode/, the reference) and MuJoCo (src/sim/mujoco/, whose body is tested in
// tests/sim/mujoco/mujoco_scene_test.cpp), measured against docs/MODEL.md's physical criteria; and the
// configuration of the engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/config.h"
#include "core/error.h"
#include "sim/mujoco/mujoco_scene.h"
#include "sim/ode/ode_scene.h"
#include "sim/scene.h"
#include "sim/scene_config.h"
#include "sim/trial.h"
#include "support/fixtures.h"

namespace snakebot {
namespace {

using test::engine;

// Steps a scene for `seconds` with every servo holding still, at the trial's physics step.
void run(sim::Scene& s, const Config& c, double seconds) {
  const double dt = c.trial.control_dt() / c.physics.substeps;
  for (long i = 0, n = std::lround(seconds / dt); i < n; ++i) {
    for (int j = 0; j < s.joints(); ++j) s.set_velocity(j, 0, 0);
    s.step(dt);
  }
}

// The physical criteria of docs/MODEL.md "MuJoCo" (the calibration), measured in both engines. Each prints
// its figures: `ctest -R EngineCriteria -V`.
std::unique_ptr<sim::Scene> scene_of(const Config& c, const std::vector<sim::Obstacle>& obstacles) {
  if (c.physics.engine == Engine::Mujoco)
    return std::make_unique<sim::mujoco::MujocoScene>(sim::scene_config(c), obstacles);
  return std::make_unique<sim::ode::OdeScene>(sim::scene_config(c), obstacles);
}

double resting_sink(const Config& c) {
  auto s = sim::make_scene(c.world, sim::scene_config(c));
  run(*s, c, 1.0);
  double worst = 0;
  for (int i = 0; i < s->segments(); ++i) worst = std::max(worst, c.body.radius - s->position(i)[2]);
  return worst;
}

TEST(EngineCriteria, ARestingBodySinksNoMoreInMujocoThanInOde) {
  const double ode = resting_sink(engine("ode")), mj = resting_sink(engine("mujoco"));
  std::cout << "resting sink (deepest segment after 1 s): ODE " << ode << ", MuJoCo " << mj << "\n";
  EXPECT_GT(ode, 0.0);
  EXPECT_LE(mj, std::max(ode, 1e-5));
}

// A thin plate (0.5 x 0.5 x 0.05, 0.25 kg: it would slide long before it tips) on a static slab tilted by
// atan(slope); returns how far it moved in 1 s. Coulomb's law with mu = 5: it stays below slope 5 and
// slides above it.
double slide_on_slope(const Config& c, double slope) {
  const double theta = std::atan(slope);
  const sim::Quat q{std::cos(theta / 2), std::sin(theta / 2), 0, 0};  // about +X
  const sim::Vec3 normal{0, -std::sin(theta), std::cos(theta)};
  const sim::Vec3 slab_at{6, 0, 2};
  const double gap = 0.1 + 0.025;  // half the slab's thickness + half the plate's
  sim::Obstacle slab{{3, 4, 0.2}, slab_at, q, false, 0};
  sim::Obstacle plate{{0.5, 0.5, 0.05},
                      {slab_at[0] + gap * normal[0], slab_at[1] + gap * normal[1], slab_at[2] + gap * normal[2]},
                      q,
                      true,
                      0.25};
  auto s = scene_of(c, {slab, plate});
  const sim::Vec3 start = s->dynamic_poses().at(0).position;
  run(*s, c, 1.0);
  const sim::Vec3 end = s->dynamic_poses().at(0).position;
  return std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
}

TEST(EngineCriteria, FrictionHoldsJustBelowMuAndSlidesJustAbove) {
  for (const char* name : {"ode", "mujoco"}) {
    const Config c = engine(name);
    const double below = slide_on_slope(c, 4.5), above = slide_on_slope(c, 5.5);
    std::cout << name << ": plate moved " << below << " in 1 s on slope 4.5, " << above << " on slope 5.5\n";
    EXPECT_LT(below, 0.01) << name;
    EXPECT_GT(above, 0.1) << name;  // Coulomb: 0.5 g (sin - 5 cos) t^2 = 0.44
  }
}

TEST(MujocoConfig, AnUnknownEngineIsAnErrorNamingTheKey) {
  try {
    load_config({}, {"physics.engine=\"bullet\""});
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("physics.engine"), std::string::npos) << e.what();
  }
}

TEST(MujocoConfig, AnOdeOnlyValueUnderMujocoIsAnErrorNamingTheKey) {
  for (const char* set :
       {"physics.solver=\"quick\"", "contact.stiffness=1e5", "physics.erp=0.5", "contact.rolling_resistance=0.015"}) {
    try {
      load_config({}, {"physics.engine=\"mujoco\"", set});
      FAIL() << set;
    } catch (const UserError& e) {
      const std::string key = std::string(set).substr(0, std::string(set).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(load_config({}, {"physics.engine=\"mujoco\"", "contact.mu=3"}));  // both engines honour mu
}

TEST(MujocoConfig, AMujocoValueUnderOdeAndAContactFasterThanTwoStepsAreErrorsNamingTheKey) {
  const auto message = [](std::vector<std::string> sets) {
    try {
      load_config({}, sets);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"mujoco.servo_gain=5"}).find("mujoco.servo_gain"), std::string::npos);
  // 10 ms MuJoCo steps cannot make a 4 ms contact.
  EXPECT_NE(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1"}).find("mujoco.contact_timeconst"),
            std::string::npos);
  EXPECT_NE(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1", "mujoco.contact_timeconst=0.02",
                     "mujoco.limit_timeconst=0.02"})
                .find("mujoco.servo_timeconst"),
            std::string::npos);
  EXPECT_EQ(message({"physics.engine=\"mujoco\"", "mujoco.inner_steps=1", "mujoco.contact_timeconst=0.02",
                     "mujoco.limit_timeconst=0.02", "mujoco.servo_timeconst=0.02"}),
            "");
}

}  // namespace
}  // namespace snakebot
