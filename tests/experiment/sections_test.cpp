// Tests for experiment/sections.cpp: the table of the paper's sections is well formed (one row per section,
// an experiment for each, an order that computes the sections whose gaits others read first) and its
// verdicts of a campaign that has not run.
#include "experiment/sections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "experiment/experiment.h"
#include "support/scratch_dir.h"

namespace snakebot::experiment {
namespace {

TEST(Sections, EachSectionHasItsOwnNameAndRunsAKnownExperiment) {
  std::set<std::string> names;
  for (const Section& s : paper_sections()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name << " twice";
    EXPECT_NO_THROW(experiment_named(s.experiment)) << s.name;
    EXPECT_FALSE(s.heading.empty()) << s.name;
    EXPECT_FALSE(s.claim.empty()) << s.name;
  }
  EXPECT_TRUE(names.contains("sidewinding"));
}

TEST(Sections, TheRunOrderIsAPermutationSortedByItsRank) {
  const auto order = sections_in_run_order();
  ASSERT_EQ(order.size(), paper_sections().size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i]->run_order, static_cast<int>(i)) << order[i]->name;
  std::set<const Section*> distinct(order.begin(), order.end());
  EXPECT_EQ(distinct.size(), order.size());
}

TEST(Sections, TheSectionsThatReadGaitsRunAfterTheSidewindingOnesTheyRead) {
  // paper.cpp points every --from of a section at DIR/sidewinding.
  const auto order = sections_in_run_order();
  ASSERT_EQ(order.front()->name, "sidewinding");
  for (const Section* s : order) {
    if (experiment_named(s->experiment).from == FromDir::Required) {
      EXPECT_GT(s->run_order, 0) << s->name;
    }
  }
}

TEST(Sections, ACampaignThatHasNotRunHasEveryVerdictNotRunEachNamingItsSection) {
  const test::ScratchDir empty("sections_empty");
  const auto verdicts = paper_verdicts(empty.path().string());
  ASSERT_FALSE(verdicts.empty());
  std::set<std::string> names;
  for (const Section& s : paper_sections()) names.insert(s.name);
  for (const Verdict& v : verdicts) {
    EXPECT_EQ(v.outcome, Outcome::NotRun) << v.claim;
    EXPECT_TRUE(names.contains(v.source)) << v.source;
  }
}

}  // namespace
}  // namespace snakebot::experiment
