// Tests for cluster/migration.cpp.
// Migration without MPI: what is sent, framing, the check on arrival (a malformed or oversized migrant is
// rejected with its reason, never thrown), and where arrivals enter the population.
#include <gtest/gtest.h>

#include "cluster/migration.h"
#include "core/config.h"
#include "gp/genome_xml.h"

namespace snakebot::cluster {
namespace {

// Constants kept inside the grammar's range (tenths).
gp::Genome constant_genome(double c) {
  c /= 10;
  gp::Genome g;
  g.h.nodes = {gp::Node{gp::Op::Const, c}};
  g.v.nodes = {gp::Node{gp::Op::Const, c}};
  return g;
}

gp::Individual member(double c, double fitness) {
  gp::Score r;
  r.fitness = fitness;
  r.trial.valid = true;
  const gp::Genome g = constant_genome(c);
  return {g, gp::canonical(g), r};
}

TEST(ClusterMigration, EmigrantsAreTheBestDistinctGenomesAsXml) {
  const std::vector<gp::Individual> pop = {member(1, 10), member(2, 30), member(2, 30), member(3, 20)};
  const std::vector<std::string> texts = emigrants(pop, 2);
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(gp::parse_genome_xml(texts[0], "t"), constant_genome(2));
  EXPECT_EQ(gp::parse_genome_xml(texts[1], "t"), constant_genome(3));
}

TEST(ClusterMigration, PackAndUnpackKeepEveryText) {
  const std::vector<std::string> texts = {"<a/>", "", "<b>x</b>"};
  EXPECT_EQ(unpack(pack(texts), texts.size()).texts, texts);
  EXPECT_EQ(unpack(pack(texts), texts.size()).surplus, 0u);
  EXPECT_TRUE(unpack("", 4).texts.empty());
}

TEST(ClusterMigration, AMessageOfMoreTextsThanMigrantsKeepsOnlyTheFirstAndCountsTheRest) {
  // A million empty texts: counted, never copied (docs/HARDENING.md "Limits").
  const std::string hostile = "<a/>" + std::string(1000000, '\0') + "tail";
  const Unpacked u = unpack(hostile, 3);
  EXPECT_EQ(u.texts, (std::vector<std::string>{"<a/>", "", ""}));
  EXPECT_EQ(u.surplus, 1000000u - 2u);  // 1,000,000 separators end 1,000,000 texts; "tail" is one more
}

TEST(ClusterMigration, ValidMigrantIsAccepted) {
  const Config config = load_config();
  std::string reason;
  const auto g = receive_migrant(gp::genome_to_xml(constant_genome(5)), config.gp, reason);
  ASSERT_TRUE(g.has_value()) << reason;
  EXPECT_EQ(*g, constant_genome(5));
  EXPECT_TRUE(reason.empty());
}

TEST(ClusterMigration, MalformedMigrantIsRejectedWithAReason) {
  const Config config = load_config();
  for (const std::string& bad : {corrupted(gp::genome_to_xml(constant_genome(5))), std::string("not xml"),
                                 std::string("<genome/>"), std::string()}) {
    std::string reason;
    EXPECT_FALSE(receive_migrant(bad, config.gp, reason).has_value()) << bad;
    EXPECT_FALSE(reason.empty()) << bad;
    EXPECT_EQ(reason.find('\n'), std::string::npos) << "one line for migration.log: " << reason;
  }
}

TEST(ClusterMigration, MigrantOverTheSizeLimitsIsRejected) {
  Config config = load_config();
  gp::Genome big = constant_genome(1);
  big.h.nodes = {gp::Node{gp::Op::Add}, gp::Node{gp::Op::Const, 1}, gp::Node{gp::Op::Const, 2}};
  config.gp.max_nodes = 2;
  std::string reason;
  EXPECT_FALSE(receive_migrant(gp::genome_to_xml(big), config.gp, reason).has_value());
  EXPECT_NE(reason.find("gp.max_nodes"), std::string::npos) << reason;
}

TEST(ClusterMigration, ArrivalsReplaceTheWorstFirst) {
  const std::vector<gp::Individual> pop = {member(1, 10), member(2, 5), member(3, 30), member(4, 7)};
  std::vector<gp::Genome> population;
  for (const auto& m : pop) population.push_back(m.genome);
  EXPECT_EQ(replace_worst(population, pop, {constant_genome(8), constant_genome(9)}), 2u);
  EXPECT_EQ(population[1], constant_genome(8));  // fitness 5, the worst
  EXPECT_EQ(population[3], constant_genome(9));  // fitness 7
  EXPECT_EQ(population[0], constant_genome(1));
  EXPECT_EQ(population[2], constant_genome(3));
}

TEST(ClusterMigration, AnIslandKeepsAtLeastItsBestMember) {
  const std::vector<gp::Individual> pop = {member(1, 10), member(2, 5)};
  std::vector<gp::Genome> population = {pop[0].genome, pop[1].genome};
  EXPECT_EQ(replace_worst(population, pop, {constant_genome(8), constant_genome(9), constant_genome(7)}), 1u);
  EXPECT_EQ(population[0], constant_genome(1));
  EXPECT_EQ(population[1], constant_genome(8));
}

}  // namespace
}  // namespace snakebot::cluster
