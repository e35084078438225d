// Tests for src/sim/mujoco/mujoco_model.cpp: a model is compiled once per text and shared, a text MuJoCo
// cannot compile is a bug (logic_error), and a MuJoCo error is a PhysicsFailure, not exit().
#include "sim/mujoco/mujoco_model.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sim/physics_failure.h"

namespace snakebot::sim::mujoco {
namespace {

std::string ball(double radius) {
  return "<mujoco><worldbody><body><freejoint/><geom type=\"sphere\" size=\"" + std::to_string(radius) +
         "\"/></body></worldbody></mujoco>";
}

TEST(MujocoModel, OneTextIsCompiledOnceAndShared) {
  const auto a = compiled_model(ball(0.2)), b = compiled_model(ball(0.2));
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->nbody, 2);
  EXPECT_DOUBLE_EQ(a->geom_size[0], 0.2);
  const auto c = compiled_model(ball(0.3));
  EXPECT_NE(c.get(), a.get());
  EXPECT_DOUBLE_EQ(c->geom_size[0], 0.3);
}

TEST(MujocoModel, ThreadsAskingForOneTextGetOneModel) {
  const std::string text = ball(0.125);
  std::vector<const mjModel*> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = compiled_model(text).get(); });
  for (std::thread& t : threads) t.join();
  for (const mjModel* m : got) EXPECT_EQ(m, got[0]);
}

TEST(MujocoModel, ATextMujocoCannotCompileIsALogicErrorWithItsMessage) {
  try {
    compiled_model("<mujoco><worldbody><geom type=\"sphere\"/></worldbody></mujoco>");  // a sphere needs a size
    FAIL() << "compiled";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo cannot compile the generated model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(compiled_model("not xml"), std::logic_error);
}

TEST(MujocoModel, AMujocoErrorIsAPhysicsFailure) {
  ensure_mujoco_ready();
  EXPECT_THROW(mju_error("a constructed failure"), PhysicsFailure);
}

TEST(MujocoModel, DataOfAModelSteps) {
  const auto m = compiled_model(ball(0.2));
  DataPtr d(mj_makeData(m.get()));
  ASSERT_NE(d, nullptr);
  const double z = d->qpos[2];
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  EXPECT_LT(d->qpos[2], z);  // it falls
}

}  // namespace
}  // namespace snakebot::sim::mujoco
