// Tests for cluster/trial_messages.cpp: a job and its outcome survive the trip to another rank exactly
// (genome, first score, mode; every double to the last bit), and a text that is not one of them is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cluster/trial_messages.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"

namespace snakebot::cluster {
namespace {

gp::Genome genome() {
  gp::Genome g;
  // Constants that no short decimal writes: the XML must carry every bit.
  g.h.nodes = {gp::Node{gp::Op::Add}, gp::Node{gp::Op::Const, 0.1 + 0.2}, gp::Node{gp::Op::Const, 1.0 / 3.0}};
  g.v.nodes = {gp::Node{gp::Op::Const, std::nextafter(1.0, 2.0)}};
  return g;
}

gp::Score score() {
  gp::Score s;
  s.fitness = 1.0 / 7.0;
  s.trial.valid = true;
  s.trial.heading_deg = -std::nextafter(45.0, 0.0);
  s.trial.distance = 5e-324;  // the smallest subnormal
  s.extra["fitness_first"] = 2.0 / 3.0;
  return s;
}

bool same_bits(const gp::Score& a, const gp::Score& b) { return gp::to_json(a).dump() == gp::to_json(b).dump(); }

TEST(ClusterTrialMessages, AFirstTrialJobArrivesWithItsGenomeAndMode) {
  const gp::Genome g = genome();
  for (const bool confirm : {false, true}) {
    const ReceivedJob r = parse_job(job_text(41, {&g, nullptr, confirm}, gp::genome_to_xml(g)));
    EXPECT_EQ(r.id, 41u);
    EXPECT_EQ(r.genome, g);
    EXPECT_FALSE(r.has_first);
    EXPECT_EQ(r.confirm_if_pending, confirm);
    EXPECT_EQ(r.job().first, nullptr);
  }
}

TEST(ClusterTrialMessages, AConfirmingJobCarriesTheFirstTrialsScoreExactly) {
  const gp::Genome g = genome();
  const gp::Score first = score();
  const ReceivedJob r = parse_job(job_text(7, {&g, &first, false}, gp::genome_to_xml(g)));
  ASSERT_TRUE(r.has_first);
  EXPECT_TRUE(same_bits(r.first, first));
  EXPECT_EQ(r.first.fitness, first.fitness);
  EXPECT_EQ(r.first.trial.distance, first.trial.distance);
  EXPECT_EQ(r.job().first, &r.first);
}

TEST(ClusterTrialMessages, AnOutcomeComesBackToTheLastBit) {
  const gp::TrialOutcome sent{score(), true};
  const ReceivedOutcome r = parse_outcome(outcome_text(123456789012345ULL, sent, {0.25, 0.5}));
  EXPECT_EQ(r.id, 123456789012345ULL);
  EXPECT_TRUE(r.outcome.confirmed);
  EXPECT_EQ(r.times.run, 0.25);
  EXPECT_EQ(r.times.on_rank, 0.5);
  EXPECT_TRUE(same_bits(r.outcome.score, sent.score));
  EXPECT_EQ(r.outcome.score.fitness, sent.score.fitness);
  EXPECT_EQ(r.outcome.score.extra.at("fitness_first"), 2.0 / 3.0);
}

TEST(ClusterTrialMessages, TextsThatAreNotMessagesAreRefused) {
  const gp::Genome g = genome();
  const std::string xml = gp::genome_to_xml(g);
  EXPECT_THROW(parse_job(""), std::invalid_argument);
  EXPECT_THROW(parse_job("x\nfirst\n" + xml), std::invalid_argument);
  EXPECT_THROW(parse_job("1\nsecond\n" + xml), std::invalid_argument);
  EXPECT_ANY_THROW(parse_job("1\nfirst\n<notagenome/>"));
  EXPECT_ANY_THROW(parse_job("1\nconfirm\n{}\n" + xml));  // a score without its keys
  const std::string json = gp::to_json(score()).dump();
  EXPECT_THROW(parse_outcome("1\n2\n0 0\n" + json), std::invalid_argument);
  EXPECT_THROW(parse_outcome("1\n0\nsoon\n" + json), std::invalid_argument);
  EXPECT_THROW(parse_outcome("1\n0\n0.1\n" + json), std::invalid_argument);
  EXPECT_THROW(parse_outcome("1\n0\n0.1 x\n" + json), std::invalid_argument);
  EXPECT_THROW(parse_outcome("1\n0"), std::invalid_argument);
}

}  // namespace
}  // namespace snakebot::cluster
