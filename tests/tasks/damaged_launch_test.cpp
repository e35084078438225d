// Tests for the launch rule of a damaged body, validity.launch_damage (tasks/evaluate.h, docs/MODEL.md
// "Validity"): with "controller", a limp body's flights are a launch only if the same controller flies with
// the damaged joints frozen straight or with them working. Constructed cases of both kinds on the real
// simulator, and held-out gaits: the campaign's healthy sidewinders damaged (their hops are the limp
// joints'), and the bests that evolution found with no launch rule at all (seed_literal: bounding gaits),
// which must still fail it.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/config.h"
#include "gp/genome.h"
#include "gp/genome_xml.h"
#include "sim/reference_gaits.h"
#include "sim/trial.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

const fs::path kCampaign = fs::path(SNAKEBOT_SOURCE_DIR) / "results" / "full";

// The first trial alone (no confirming trial), so that each case checks one rule.
Config config_with(std::vector<std::string> sets) {
  sets.push_back("fitness.confirm_finer=0");
  return load_config({}, sets);
}

// The bounding gait of docs/MODEL.md "Validity": a vertical travelling wave (GenH only, A = 0.8, 1.6 Hz)
// that goes forward in ballistic hops of 0.12-0.16 s.
sim::SerpenoidController bounding_wave() {
  return sim::SerpenoidController({0.8, 0.0, 2 * std::numbers::pi * 1.6 * 0.05, 0.8, 0.0});
}

// A whip (PHYSICS-NOTES): GenV = segment_ID * (time - c), which throws a light body through the air.
gp::Genome whip(double c) {
  using gp::Node;
  using gp::Op;
  gp::Expr e{{Node{Op::Mul}, Node{Op::SegmentId}, Node{Op::Sub}, Node{Op::Time}, Node{Op::Const, c}}};
  return gp::Genome{gp::Expr{{Node{Op::Const, 0.0}}}, e};
}

TEST(DamagedLaunch, ABoundingGaitWithLimpJointsIsStillALaunch) {
  for (const char* damage : {"damage.spec=\"k:1\"", "damage.spec=\"k:2\"", "damage.spec=\"k:4\""}) {
    auto wave = bounding_wave();
    const gp::Score r = tasks::scored_trial(config_with({damage, "validity.launch_damage=controller"}), wave);
    EXPECT_FALSE(r.trial.valid) << damage;
    EXPECT_EQ(r.trial.flags, std::vector<std::string>{"frozen:launch"}) << damage;
    EXPECT_EQ(r.fitness, 0.0) << damage;
  }
}

TEST(DamagedLaunch, AFlyingLightBodyWithLimpJointsIsStillALaunch) {
  int launches = 0, flew = 0;
  for (double c = 0.25; c <= 2.0; c += 0.25) {
    const std::vector<std::string> light = {"body.segment_mass=0.034", "damage.spec=\"k:2\""};
    const gp::Score as_today = tasks::scored_trial(config_with(light), whip(c));
    std::vector<std::string> frozen = light;
    frozen.push_back("validity.launch_damage=controller");
    const gp::Score r = tasks::scored_trial(config_with(frozen), whip(c));
    if (!as_today.trial.valid) ++flew;
    if (!r.trial.valid) {
      ++launches;
      EXPECT_EQ(r.trial.flags, std::vector<std::string>{"frozen:launch"}) << "c=" << c;
    }
  }
  EXPECT_GT(flew, 4);
  EXPECT_EQ(launches, flew);  // every whip the rule of a healthy body flags, the damaged body's rule flags
}

TEST(DamagedLaunch, HopsThatTheLimpJointsCauseAreNotALaunch) {
  // The campaign's run 1 sidewinder with its middle joint limp hops, all segments off the ground, for up to
  // 0.08 s; with the same joint frozen it does not leave the ground for longer than 0.05 s.
  const fs::path run = kCampaign / "sidewinding" / "runs" / "run_01";
  const gp::Genome g = gp::read_genome_file((run / "best.xml").string());
  Config config = load_recorded_config((run / "config.toml").string());
  config.fitness.confirm_finer = 0;
  config.damage.spec = "k:1";
  const gp::Score as_today = tasks::scored_trial(config, g);
  EXPECT_FALSE(as_today.trial.valid);
  EXPECT_EQ(as_today.trial.flags, std::vector<std::string>{"launch"});
  config.validity.launch_damage = LaunchDamage::Controller;
  const gp::Score forgiven = tasks::scored_trial(config, g);
  EXPECT_TRUE(forgiven.trial.valid);
  EXPECT_GT(forgiven.trial.max_airborne_s, config.validity.max_airborne_s);  // it did fly, and was judged
  EXPECT_GT(forgiven.fitness, 50.0);
  config.damage.mode = DamageMode::Frozen;
  const sim::TrialResult frozen = tasks::scored_trial(config, g).trial;
  EXPECT_TRUE(frozen.valid);
  EXPECT_LE(frozen.max_airborne_s, config.validity.max_airborne_s);
}

TEST(DamagedLaunch, TheBestsEvolvedWithoutALaunchRuleStillFailIt) {
  // seed_literal's bests: evolved with no launch rule, they bound (docs/RESULTS.md). Held out: the rule
  // was chosen before they were judged by it. Run 7 with joints 4 and 9 limp is the case the frozen trial
  // alone would forgive (frozen, it keeps a sphere on the ground; limp, it hops for 0.13 s); healthy, it
  // flies for 0.10 s, so its trial with the joints working judges it.
  int judged = 0;
  for (const auto& entry : fs::directory_iterator(kCampaign / "seed_literal" / "runs")) {
    if (!fs::exists(entry.path() / "best.xml")) continue;
    const gp::Genome g = gp::read_genome_file((entry.path() / "best.xml").string());
    for (const char* damage : {"k:1", "k:2"}) {
      Config config = config_with({"validity.launch_damage=controller"});
      config.damage.spec = damage;
      const gp::Score r = tasks::scored_trial(config, g);
      EXPECT_FALSE(r.trial.valid) << entry.path() << " " << damage;
      if (entry.path().filename() == "run_07" && std::string(damage) == "k:2")
        EXPECT_EQ(r.trial.flags, std::vector<std::string>{"healthy:launch"});
      ++judged;
    }
  }
  EXPECT_EQ(judged, 20);
}

TEST(DamagedLaunch, TheRuleChangesNothingForAHealthyOrAFrozenBody) {
  const gp::Genome g = gp::read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/evolved_sidewinding.xml");
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, std::vector<std::string>{"damage.spec=\"k:2\"", "damage.mode=frozen"}}) {
    std::vector<std::string> frozen = sets;
    frozen.push_back("validity.launch_damage=controller");
    const gp::Score a = tasks::scored_trial(load_config({}, sets), g);
    const gp::Score b = tasks::scored_trial(load_config({}, frozen), g);
    EXPECT_EQ(a.fitness, b.fitness);
    EXPECT_EQ(a.trial.flags, b.trial.flags);
    EXPECT_EQ(a.trial.com_end, b.trial.com_end);
    auto wave = bounding_wave(), same = bounding_wave();
    const gp::Score c = tasks::scored_trial(load_config({}, sets), wave);
    const gp::Score d = tasks::scored_trial(load_config({}, frozen), same);
    EXPECT_EQ(c.trial.flags, std::vector<std::string>{"launch"});
    EXPECT_EQ(c.trial.flags, d.trial.flags);
    EXPECT_EQ(c.trial.com_end, d.trial.com_end);
  }
}

TEST(DamagedLaunch, AWaveThatBoundsWithItsJointsWorkingIsALaunchThoughItStaysDownFrozen) {
  // A vertical travelling wave (A = 0.8, 1.2 Hz, omega_s 1.2) bounds healthy; with joints 4 and 9 limp it
  // still flies (0.09 s), with them frozen it does not: the trial with the joints working judges it.
  sim::SerpenoidController wave({0.8, 0.0, 2 * std::numbers::pi * 1.2 * 0.05, 1.2, 0.0});
  const gp::Score r =
      tasks::scored_trial(config_with({"damage.spec=\"k:2\"", "validity.launch_damage=controller"}), wave);
  EXPECT_FALSE(r.trial.valid);
  EXPECT_EQ(r.trial.flags, std::vector<std::string>{"healthy:launch"});
  EXPECT_GT(r.trial.max_airborne_s, 0.05);
}

TEST(DamagedLaunch, InAnObstacleWorldTheFlatTrialIsJudgedWithTheJointsFrozen) {
  auto wave = bounding_wave();
  const gp::Score r = tasks::scored_trial(
      config_with({"world.name=burial", "damage.spec=\"k:2\"", "validity.launch_damage=controller"}), wave);
  EXPECT_FALSE(r.trial.valid);
  EXPECT_EQ(r.trial.flags, std::vector<std::string>{"flat:frozen:launch"});
}

TEST(DamagedLaunch, TheBoundsAreComparedInWholeSubSteps) {
  Config config = load_config();
  const double dt = config.trial.control_dt() / config.physics.substeps;
  sim::TrialResult r;
  r.max_airborne_s = 5 * dt;  // one control step airborne: within the bound
  EXPECT_FALSE(sim::exceeds_launch_bounds(config, r));
  r.max_airborne_s = 6 * dt;
  EXPECT_TRUE(sim::exceeds_launch_bounds(config, r));
  r.max_airborne_s = 0;
  r.max_com_rise = 1.5 * 2 * config.body.radius;  // on the rise bound: within it
  EXPECT_FALSE(sim::exceeds_launch_bounds(config, r));
  r.max_com_rise += 1e-6;
  EXPECT_TRUE(sim::exceeds_launch_bounds(config, r));
}

}  // namespace
}  // namespace snakebot
