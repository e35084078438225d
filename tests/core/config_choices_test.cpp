// Tests for core/config_choices.h and core/choice.h: each choice of the config, its table of names, and
// the one parser that reads them (core/config.cpp).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <set>
#include <sstream>
#include <string>

#include "core/config.h"
#include "core/error.h"

namespace snakebot {
namespace {

// Each name once, each value once, and each parses to its value and is written back as itself.
template <Choice E>
void expect_a_name_per_value() {
  std::set<std::string_view> names;
  std::set<E> values;
  for (const ChoiceName<E>& c : choices(E{})) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    EXPECT_TRUE(values.insert(c.value).second) << c.name << ": a value named twice";
    EXPECT_EQ(to_string(c.value), c.name);
    EXPECT_EQ(parse_choice<E>(c.name), c.value);
  }
  EXPECT_EQ(parse_choice<E>(""), std::nullopt);
  EXPECT_EQ(parse_choice<E>(fmt::format("{} ", choices(E{}).front().name)), std::nullopt);  // names are exact
}

TEST(ConfigChoices, EveryNameParsesToItsValueAndIsWrittenBackAsItself) {
  expect_a_name_per_value<Engine>();
  expect_a_name_per_value<OdeSolver>();
  expect_a_name_per_value<MujocoServo>();
  expect_a_name_per_value<MujocoIntegrator>();
  expect_a_name_per_value<MujocoSolver>();
  expect_a_name_per_value<MujocoCone>();
  expect_a_name_per_value<LaunchWorld>();
  expect_a_name_per_value<LaunchDamage>();
  expect_a_name_per_value<WorldKind>();
  expect_a_name_per_value<RuggedObstacles>();
  expect_a_name_per_value<DamageMode>();
  expect_a_name_per_value<SegmentNumbering>();
  expect_a_name_per_value<TimeUnit>();
  expect_a_name_per_value<TaskKind>();
  expect_a_name_per_value<ConfirmEngine>();
  expect_a_name_per_value<LocalSearchMethod>();
  expect_a_name_per_value<LocalSearchConstants>();
}

TEST(ConfigChoices, AChoiceIsFormattedAndStreamedByItsName) {
  EXPECT_EQ(fmt::format("{}", Engine::Mujoco), "mujoco");
  EXPECT_EQ(fmt::format("[{:>8}]", WorldKind::Pen), "[     pen]");  // a string's format spec
  std::ostringstream os;
  os << LocalSearchMethod::Crs2;
  EXPECT_EQ(os.str(), "crs2");
}

TEST(ConfigChoices, TheLoaderReadsAChoiceByItsNameAndListsTheNamesInTheTablesOrder) {
  const Config c = load_config({}, {"physics.engine=mujoco", "mujoco.integrator=\"rk4\"", "world.name=tunnel"});
  EXPECT_EQ(c.physics.engine, Engine::Mujoco);
  EXPECT_EQ(c.mujoco.integrator, MujocoIntegrator::Rk4);
  EXPECT_EQ(c.world.name, WorldKind::Tunnel);
  try {
    load_config({}, {"physics.engine=mujoco", "mujoco.integrator=verlet"});
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(),
                 "--set mujoco.integrator=verlet: mujoco.integrator: \"verlet\" is not one of euler, implicit, rk4");
  }
}

TEST(ConfigChoices, TheOtherEngineOfEachIsTheOtherOne) {
  EXPECT_EQ(other_engine(Engine::Ode), Engine::Mujoco);
  EXPECT_EQ(other_engine(Engine::Mujoco), Engine::Ode);
}

}  // namespace
}  // namespace snakebot
