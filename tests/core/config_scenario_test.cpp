// Tests for core/config.cpp (its [world], [damage] and [fitness] sections), core/damage_spec.cpp.
// The config of worlds, damage and tasks: seed defaults, flags that name themselves, checks across keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "core/error.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

std::string error_of(const std::vector<std::string>& sets, const std::vector<FlagValue>& flags = {}) {
  try {
    load_config({}, sets, flags);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigScenario, DefaultsAreTheSeedsFigures) {
  Config c = load_config();
  EXPECT_EQ(c.world.name, WorldKind::Flat);
  EXPECT_EQ(c.world.box_count, 80);                     // seed 3.2: 80 boxes
  EXPECT_EQ(c.world.rugged_count, 200);                 // 200 obstacles...
  EXPECT_DOUBLE_EQ(c.world.rugged_min_diameters, 0.1);  // ...of 0.1 .. 1 diameter
  EXPECT_DOUBLE_EQ(c.world.rugged_max_diameters, 1.0);
  EXPECT_DOUBLE_EQ(c.world.pen_height_diameters, 1.0);    // walls one diameter high
  EXPECT_DOUBLE_EQ(c.world.tunnel_width_diameters, 3.0);  // seed 3.1: three diameters wide
  EXPECT_EQ(c.damage.spec, "");
  EXPECT_EQ(c.fitness.task, TaskKind::Any);
  EXPECT_DOUBLE_EQ(c.fitness.head_target_diameters, 3.0);  // seed Fig. 7: ~3 diameters
}

TEST(ConfigScenario, FlagsSetTheirKeyLiterallyAndNameThemselvesInErrors) {
  Config c =
      load_config({}, {"world.name=pen"}, {{"--world", "world.name", "rugged"}, {"--damage", "damage.spec", "3"}});
  EXPECT_EQ(c.world.name, WorldKind::Rugged);  // flags come after --set
  EXPECT_EQ(c.damage.spec, "3");               // a string, though it reads as a number
  EXPECT_EQ(error_of({}, {{"--world", "world.name", "bogus"}}),
            "--world bogus: world.name: \"bogus\" is not one of flat, boxes, burial, rugged, pen, tunnel");
  EXPECT_EQ(error_of({}, {{"--task", "fitness.task", "bogus"}}),
            "--task bogus: fitness.task: \"bogus\" is not one of any, forward, tunnel, head");
}

TEST(ConfigScenario, DamageIsCheckedAgainstTheBodyAndNamesWhereItCameFrom) {
  EXPECT_EQ(error_of({}, {{"--damage", "damage.spec", "99"}}),
            "--damage 99: damage.spec: joint 99 is out of range: the body has joints 0..13");
  EXPECT_EQ(error_of({"damage.spec=k:4", "body.segments=5"}), "");
  EXPECT_EQ(error_of({"damage.spec=k:5", "body.segments=5"}),
            "--set damage.spec=k:5: damage.spec: \"k:5\": the body has only 4 joints");
  EXPECT_EQ(load_config({}, {"damage.spec=7"}).damage.spec, "7");  // --set takes a bare index too
}

TEST(ConfigScenario, TheTunnelTaskNeedsTheTunnelWorld) {
  EXPECT_NE(error_of({"fitness.task=tunnel"}).find("needs world.name \"tunnel\""), std::string::npos);
  EXPECT_EQ(error_of({"fitness.task=tunnel", "world.name=tunnel"}), "");
}

TEST(ConfigScenario, RuggedSizesMustBeARange) {
  EXPECT_NE(error_of({"world.rugged_min_diameters=0.8", "world.rugged_max_diameters=0.5"}).find("exceeds"),
            std::string::npos);
}

TEST(ConfigScenario, StringsReadBackFromTheDump) {
  Config c = load_config({}, {"damage.spec=\"3,7\"", "world.name=burial", "world.seed=9"});
  const std::string text = to_toml(c);
  const test::ScratchDir scratch("scenario_dump");
  const auto f = scratch.path() / "dump.toml";
  std::ofstream(f) << text;
  const Config d = load_config({f.string()});
  EXPECT_EQ(d.damage.spec, "3,7");
  EXPECT_EQ(d.world.name, WorldKind::Burial);
  EXPECT_EQ(d.world.seed, 9);
  EXPECT_EQ(to_toml(d), text);
}

}  // namespace
}  // namespace snakebot
