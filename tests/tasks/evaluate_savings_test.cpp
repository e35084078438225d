// Tests for the exact savings of the scoring (docs/PERFORMANCE.md "Exact savings"; sim/trial.cpp,
// tasks/evaluate.cpp, gp/engine.cpp): ending a trial where it was decided and skipping confirming trials
// that cannot change the result give the same fitness, validity, flags and heading as running every
// trial to its full length — for random genomes as evolution meets them and for the shipped genomes in
// every world.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/config.h"
#include "gp/engine.h"
#include "gp/genome_xml.h"
#include "gp/tree_gen.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

gp::Evaluator without_savings(const Config& config) {
  gp::Evaluator e = tasks::genome_evaluator(config);
  e.first = [config](const gp::Genome& g) { return tasks::first_trial(config, g, {.to_full_length = true}); };
  return e;
}

void expect_same(const std::vector<gp::Individual>& with, const std::vector<gp::Individual>& without,
                 const std::string& what, int& invalid) {
  ASSERT_EQ(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) {
    const gp::Score &a = with[i].result, &b = without[i].result;
    EXPECT_EQ(a.fitness, b.fitness) << what << " #" << i;
    EXPECT_EQ(a.trial.valid, b.trial.valid) << what << " #" << i;
    EXPECT_EQ(a.trial.flags, b.trial.flags) << what << " #" << i;
    EXPECT_EQ(a.trial.heading_deg, b.trial.heading_deg) << what << " #" << i;
    EXPECT_EQ(a.extra, b.extra) << what << " #" << i;
    invalid += !a.trial.valid;
  }
}

std::vector<gp::Individual> score(const gp::Evaluator& e, const Config& config,
                                  const std::vector<gp::Genome>& genomes) {
  gp::Engine engine(config.gp, e, 2);
  gp::FitnessCache cache;
  int simulated = 0;
  return engine.evaluate_population(genomes, cache, simulated);
}

TEST(ScoringSavings, RandomGenomesScoreTheSameWithAndWithoutThem) {
  // 300 genomes of a random generation 0 on trials shortened to 0.8 s (the savings concern how a trial
  // ends, not how long it is): a good part of them are invalid, most of those launches.
  const Config config = load_config({}, {"trial.steps=16", "gp.population=300"});
  gp::Rng rng(17);
  const std::vector<gp::Genome> genomes = gp::initial_population(rng, config.gp);
  int invalid = 0;
  expect_same(score(tasks::genome_evaluator(config), config, genomes), score(without_savings(config), config, genomes),
              "random", invalid);
  EXPECT_GT(invalid, 10);  // the savings were exercised
}

TEST(ScoringSavings, ShippedGenomesScoreTheSameInEveryWorld) {
  std::vector<gp::Genome> genomes;
  for (const auto& entry : std::filesystem::directory_iterator(kGenomes))
    if (entry.path().extension() == ".xml") genomes.push_back(gp::read_genome_file(entry.path().string()));
  ASSERT_GE(genomes.size(), 5u);
  for (const char* world : {"flat", "boxes", "burial", "rugged", "pen", "tunnel"}) {
    // Smaller worlds than the defaults (settling 80 boxes alone costs seconds of exact-solver time): what
    // is compared is how trials end, the same in any world.
    const Config config = load_config({}, {std::string("world.name=") + world, "trial.steps=40", "world.box_count=24",
                                           "world.settle_s=0.5", "world.rugged_count=60"});
    int invalid = 0;
    expect_same(score(tasks::genome_evaluator(config), config, genomes),
                score(without_savings(config), config, genomes), world, invalid);
  }
}

}  // namespace
}  // namespace snakebot
