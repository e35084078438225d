// Tests for src/cluster/trial_farm.cpp across MPI ranks (the job of tests/cluster/mpi/main.cpp): rank 0
// leads a TrialFarm, every other rank serves its trials. Every job of a batch runs once and its outcome lands
// in the job's own slot, bit for bit what one process gives (first trials, first and confirming trials in
// one job, confirming trials that carry their first trial's score); a batch under another configuration
// runs with it on every rank; rank 0 with no slots of its own sends every job away; the farm counts every
// rank's slots and its jobs. The trials are real, short (40 steps) and of distinct genomes, so that a result
// in the wrong slot shows.
#include "cluster/trial_farm.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "cluster/mpi_collectives.h"
#include "gp/evaluator.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"
#include "gp/trial_job.h"
#include "tasks/evaluate.h"

namespace snakebot::cluster {
namespace {

Config short_trials(int steps = 40) { return load_config({}, {fmt::format("trial.steps={}", steps)}); }

// Travelling waves of eight amplitudes and wave numbers: each moves differently.
std::vector<gp::Genome> genomes() {
  std::vector<gp::Genome> all;
  for (int k = 1; k <= 8; ++k)
    all.push_back(gp::parse_genome_xml(fmt::format(R"(<genome>
  <GenH><mul><const value="{}"/><sin><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="{}"/><segment_ID/></mul></add></sin></mul></GenH>
  <GenV><mul><const value="0.2"/><cos><add><mul><const value="0.6"/><time/></mul>
    <mul><const value="0.6"/><segment_ID/></mul></add></cos></mul></GenV>
</genome>)",
                                                   0.1 * k, 0.3 + 0.1 * k),
                                       fmt::format("wave_{}", k)));
  return all;
}

// First trials; every other one with its confirming trial in the same job when the first is pending.
std::vector<gp::TrialJob> first_jobs(const std::vector<gp::Genome>& g) {
  std::vector<gp::TrialJob> jobs;
  for (std::size_t i = 0; i < g.size(); ++i) jobs.push_back({&g[i], nullptr, i % 2 == 1});
  return jobs;
}

std::string text(const gp::TrialOutcome& o) {
  return gp::to_json(o.score).dump() + (o.confirmed ? " confirmed" : " first only");
}

// What one process gives for each job: the evaluator of a plain run, no farm.
std::vector<std::string> one_process(const Config& config, const std::vector<gp::TrialJob>& jobs) {
  const gp::Evaluator local = tasks::genome_evaluator(config);
  std::vector<std::string> out;
  for (const gp::TrialJob& job : jobs) out.push_back(text(gp::run_trial_job(local, job)));
  return out;
}

std::vector<std::string> texts(const std::vector<gp::TrialOutcome>& outcomes) {
  std::vector<std::string> out;
  for (const gp::TrialOutcome& o : outcomes) out.push_back(text(o));
  return out;
}

// Rank 0 leads a farm with `own_threads` slots of its own through `lead`; every other rank serves `threads`
// slots until the farm ends (its destructor tells them to stop).
void with_farm(int own_threads, int threads, const std::function<void(TrialFarm&)>& lead) {
  if (world_rank() != 0) {
    serve_trials(threads);
    return;
  }
  TrialFarm farm(own_threads);
  lead(farm);
}

TEST(TrialFarmOverRanks, EveryJobRunsOnceInItsOwnSlotWithTheResultsOfOneProcess) {
  const Config config = short_trials();
  const std::vector<gp::Genome> g = genomes();
  const std::vector<gp::TrialJob> jobs = first_jobs(g);
  with_farm(1, 1, [&](TrialFarm& farm) {
    const std::vector<std::string> expected = one_process(config, jobs);
    // Distinct results, none of them an outcome left unset: a job run twice, into another's slot, or not at
    // all, shows below.
    std::set<std::string> distinct(expected.begin(), expected.end());
    distinct.insert(text(gp::TrialOutcome{}));
    EXPECT_EQ(distinct.size(), jobs.size() + 1);

    const std::vector<gp::TrialOutcome> outcomes = farm.evaluator(config).batch(jobs);
    EXPECT_EQ(texts(outcomes), expected);
    int confirmed = 0;
    for (const gp::TrialOutcome& o : outcomes) confirmed += o.confirmed ? 1 : 0;
    EXPECT_GT(confirmed, 0);  // some first trials were pending: both modes of a first-trial job ran
    EXPECT_EQ(farm.account().jobs, static_cast<std::int64_t>(jobs.size()));
    EXPECT_GE(farm.account().remote_jobs, world_size() - 1);  // the other ranks are served first
    EXPECT_LE(farm.account().remote_jobs, static_cast<std::int64_t>(jobs.size()));
    EXPECT_GT(farm.account().bytes_out, 0);
    EXPECT_GT(farm.account().bytes_back, 0);
  });
}

TEST(TrialFarmOverRanks, AConfirmingJobCarriesItsFirstTrialToTheRankThatRunsIt) {
  const Config config = short_trials();
  const std::vector<gp::Genome> g = genomes();
  with_farm(0, 1, [&](TrialFarm& farm) {  // rank 0 runs nothing: every job travels
    const gp::Evaluator local = tasks::genome_evaluator(config);
    std::vector<gp::Score> firsts;
    for (const gp::Genome& genome : g) firsts.push_back(local.first(genome));
    std::vector<gp::TrialJob> jobs;
    for (std::size_t i = 0; i < g.size(); ++i) jobs.push_back({&g[i], &firsts[i], false});
    const std::vector<std::string> expected = one_process(config, jobs);
    const std::vector<gp::TrialOutcome> outcomes = farm.evaluator(config).batch(jobs);
    EXPECT_EQ(texts(outcomes), expected);
    int ran = 0;  // confirming trials that ran (a first trial not pending comes back as it went)
    for (const gp::TrialOutcome& o : outcomes) {
      EXPECT_TRUE(o.confirmed);
      ran += o.score.extra.contains("fitness_confirm") ? 1 : 0;
    }
    EXPECT_GT(ran, 0);
  });
}

TEST(TrialFarmOverRanks, WithNoSlotsOfItsOwnRankZeroSendsEveryJobAway) {
  const Config config = short_trials();
  const std::vector<gp::Genome> g = genomes();
  const std::vector<gp::TrialJob> jobs = first_jobs(g);
  with_farm(0, 2, [&](TrialFarm& farm) {
    EXPECT_EQ(farm.ranks(), world_size());
    EXPECT_EQ(farm.slots(), 2 * (world_size() - 1));
    EXPECT_EQ(texts(farm.evaluator(config).batch(jobs)), one_process(config, jobs));
    EXPECT_EQ(farm.account().jobs, static_cast<std::int64_t>(jobs.size()));
    EXPECT_EQ(farm.account().remote_jobs, static_cast<std::int64_t>(jobs.size()));
  });
}

TEST(TrialFarmOverRanks, EachBatchRunsWithItsOwnConfigurationOnEveryRank) {
  const Config a = short_trials(40), b = short_trials(60);
  const std::vector<gp::Genome> g = genomes();
  const std::vector<gp::TrialJob> jobs = first_jobs(g);
  with_farm(0, 1, [&](TrialFarm& farm) {
    const std::vector<std::string> in_a = one_process(a, jobs), in_b = one_process(b, jobs);
    EXPECT_NE(in_a, in_b);  // the configurations give other results
    const gp::Evaluator farmed_a = farm.evaluator(a), farmed_b = farm.evaluator(b);
    EXPECT_EQ(texts(farmed_a.batch(jobs)), in_a);
    EXPECT_EQ(texts(farmed_b.batch(jobs)), in_b);
    EXPECT_EQ(texts(farmed_a.batch(jobs)), in_a);  // and back
    EXPECT_EQ(farm.account().jobs, static_cast<std::int64_t>(3 * jobs.size()));
  });
}

TEST(TrialFarmOverRanks, AnEmptyBatchRunsAndSendsNothing) {
  with_farm(1, 1, [&](TrialFarm& farm) {
    EXPECT_TRUE(farm.evaluator(short_trials()).batch({}).empty());
    EXPECT_EQ(farm.account().jobs, 0);
    EXPECT_EQ(farm.account().bytes_out, 0);
  });
}

TEST(TrialFarmOverRanks, TheFarmCountsEveryRanksSlots) {
  with_farm(2, 3, [&](TrialFarm& farm) {
    EXPECT_EQ(farm.ranks(), world_size());
    EXPECT_EQ(farm.slots(), 2 + 3 * (world_size() - 1));
  });
}

}  // namespace
}  // namespace snakebot::cluster
