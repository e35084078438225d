// Tests for tasks/joint_spread.cpp and fitness.min_joint_spread (tasks/evaluate.cpp; docs/TASKS.md "Joints
// in unison"): a genome that commands every joint alike is scored 0 without a trial when the rule is on,
// and nothing else changes.
#include <gtest/gtest.h>

#include <string>

#include "core/config.h"
#include "core/error.h"
#include "gp/engine.h"
#include "gp/genome_xml.h"
#include "gp/tree_gen.h"
#include "tasks/evaluate.h"
#include "tasks/joint_spread.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

// The best genome of the campaign's sidewinding run 2 (68.5 at Table 1's budget): GenH = cos t,
// GenV = sin(pi sin t), every joint alike -- the body rolls sideways as one arc.
gp::Genome rolling_arc() {
  return gp::parse_genome_xml(
      "<genome><GenH><cos><time/></cos></GenH>"
      "<GenV><sin><mul><Pi/><sin><time/></sin></mul></sin></GenV></genome>",
      "rolling_arc");
}

struct CountingSink : sim::FrameSink {
  int frames = 0;
  void frame(const sim::Frame&) override { ++frames; }
};

TEST(JointSpread, IsZeroForJointsInUnisonAndAboutTheAmplitudeForAWave) {
  const Config config = load_config();
  EXPECT_LT(tasks::commanded_joint_spread(config, rolling_arc()), 1e-12);
  // The shipped serpenoid: a wave of 0.8 rad per joint, amplitude 0.3 on both actuators -> close to 0.3 + 0.3.
  const double wave = tasks::commanded_joint_spread(config, gp::read_genome_file(kGenomes + "sidewinding.xml"));
  EXPECT_GT(wave, 0.5);
  EXPECT_LE(wave, 0.6 + 1e-12);
}

TEST(JointSpread, WithTheRuleOffARollingArcIsScoredAsAnyGait) {
  const gp::Score off = tasks::scored_trial(load_config({}, {"trial.steps=60"}), rolling_arc());
  EXPECT_TRUE(off.trial.valid);
  EXPECT_GT(off.fitness, 10);  // it rolls
  EXPECT_GT(off.trial.distance, 0.5);
}

TEST(JointSpread, WithTheRuleOnARollingArcScoresZeroUnsimulatedWithTheUnisonFlag) {
  const Config config = load_config({}, {"trial.steps=60", "fitness.min_joint_spread=0.05"});
  for (const gp::Score& s : {tasks::scored_trial(config, rolling_arc()), tasks::first_trial(config, rolling_arc())}) {
    EXPECT_FALSE(s.trial.valid);
    EXPECT_EQ(s.fitness, 0);
    EXPECT_EQ(s.trial.flags, std::vector<std::string>{tasks::kUnisonFlag});
    EXPECT_EQ(s.trial.distance, 0);  // no trial was run
    EXPECT_TRUE(s.extra.empty());
    EXPECT_FALSE(tasks::confirmation_pending(config, s));
  }
  // Recorded (replay, eval --loop), the trial runs so that the recording shows the gait; the score is the same.
  CountingSink sink;
  const gp::Score recorded = tasks::scored_trial(config, rolling_arc(), &sink);
  EXPECT_EQ(sink.frames, 61);
  EXPECT_FALSE(recorded.trial.valid);
  EXPECT_EQ(recorded.fitness, 0);
  EXPECT_EQ(recorded.trial.flags, std::vector<std::string>{tasks::kUnisonFlag});
  EXPECT_GT(recorded.trial.distance, 0.5);
}

TEST(JointSpread, TheRuleLeavesEveryGenomeAboveItsThresholdAsItWas) {
  // A random generation 0: the members above the threshold score bit for bit as without the rule, those
  // below it (a fifth of them never read segment_ID) score 0 with the flag.
  const Config off = load_config({}, {"trial.steps=16", "gp.population=120"});
  Config on = off;
  on.fitness.min_joint_spread = 0.05;
  gp::Rng rng(23);
  const std::vector<gp::Genome> genomes = gp::initial_population(rng, off.gp);
  int rejected = 0;
  for (const gp::Genome& g : genomes) {
    const gp::Score a = tasks::scored_trial(on, g), b = tasks::scored_trial(off, g);
    if (tasks::commanded_joint_spread(on, g) < 0.05) {
      ++rejected;
      EXPECT_EQ(a.trial.flags, std::vector<std::string>{tasks::kUnisonFlag});
      EXPECT_EQ(a.fitness, 0);
      continue;
    }
    EXPECT_EQ(a.fitness, b.fitness);
    EXPECT_EQ(a.trial.valid, b.trial.valid);
    EXPECT_EQ(a.trial.flags, b.trial.flags);
    EXPECT_EQ(a.trial.heading_deg, b.trial.heading_deg);
  }
  EXPECT_GT(rejected, 10);
  EXPECT_LT(rejected, 60);
}

TEST(JointSpread, EvolutionUnderTheRuleEndsOnAWave) {
  // A small evolution: whatever it finds, its best commands its joints apart (or scores 0).
  const Config config =
      load_config({}, {"trial.steps=30", "gp.population=24", "gp.generations=2", "fitness.min_joint_spread=0.05"});
  gp::RunState state = gp::new_run(config.gp);
  gp::Engine engine(config.gp, tasks::genome_evaluator(config), 2);
  engine.run(
      state, [](const gp::RunState&, std::span<const gp::Individual>) {}, [] { return false; });
  ASSERT_TRUE(state.best.has_value());
  ASSERT_GT(state.best->result.fitness, 0);
  EXPECT_GE(tasks::commanded_joint_spread(config, state.best->genome), 0.05);
}

TEST(JointSpread, TheThresholdIsCheckedAsAnyConfigValue) {
  EXPECT_THROW(load_config({}, {"fitness.min_joint_spread=-0.1"}), UserError);
  EXPECT_THROW(load_config({}, {"fitness.min_joint_spread=2"}), UserError);
  EXPECT_EQ(load_config().fitness.min_joint_spread, 0.0);  // off: the seed's scoring
}

}  // namespace
}  // namespace snakebot
