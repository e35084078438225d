// The full-size campaign kept in git (results/full/, docs/RESULTS.md "The seed's experiments at full size"):
// a REGRESSION PIN OF ITS FILES. The campaign took about 30 hours of both cores and is not run again by the
// suite, so these check, in seconds, that what the repository says it measured is what this code gives:
//  - every finished run's best gait, scored again under its run's own config.toml, has the fitness, the
//    validity and the task's figures of its best.json (a change to the physics, a task or the scoring that
//    would move a kept number fails here; the campaign's files are then re-scored or the change reconsidered);
//  - the verdicts computed from the sections' files now are the ones its summary.md prints, and its
//    paper.html is the page those files give now.
// Only the light files are read (no replays, no checkpoints of finished runs), as on a fresh clone.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/files.h"
#include "experiment/paper_page.h"
#include "experiment/runs.h"
#include "experiment/sections.h"
#include "experiment/verdicts.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

const fs::path kCampaign = fs::path(SNAKEBOT_SOURCE_DIR) / "results" / "full";

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_file(path.string())); }

class CommittedCampaign : public testing::TestWithParam<std::string> {};

TEST_P(CommittedCampaign, EveryBestGaitScoresAsItsBestJsonSays) {
  const std::vector<std::string> runs = experiment::finished_run_dirs((kCampaign / GetParam()).string());
  ASSERT_FALSE(runs.empty()) << kCampaign / GetParam();
  for (const fs::path run : runs) {
    SCOPED_TRACE(run.string());
    const nlohmann::json best = read_json(run / "best.json");
    const Config config = load_recorded_config((run / "config.toml").string());
    const gp::Score score = tasks::scored_trial(config, gp::read_genome_file((run / "best.xml").string()));
    // The same binary's trial is deterministic; the margin covers only a compiler's different rounding.
    const auto near = [](double recorded) { return 1e-9 * std::max(1.0, std::abs(recorded)); };
    EXPECT_NEAR(score.fitness, best.at("fitness").get<double>(), near(best.at("fitness").get<double>()));
    EXPECT_EQ(score.trial.valid, best.at("valid").get<bool>());
    std::vector<std::string> recorded_keys, scored_keys;
    for (const auto& [key, value] : best.at("extra").items()) {
      recorded_keys.push_back(key);
      if (score.extra.count(key)) {
        EXPECT_NEAR(score.extra.at(key), value.get<double>(), near(value.get<double>())) << key;
      }
    }
    for (const auto& [key, value] : score.extra) scored_keys.push_back(key);
    std::sort(recorded_keys.begin(), recorded_keys.end());
    EXPECT_EQ(scored_keys, recorded_keys);  // a figure the task no longer gives, or a new one, is a change too
  }
}

INSTANTIATE_TEST_SUITE_P(Sections, CommittedCampaign,
                         testing::Values("sidewinding", "adaptation", "forward", "tunnel", "head", "seed_literal"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(CommittedCampaignVerdicts, AreWhatTheSectionsFilesGiveNow) {
  const std::vector<experiment::Verdict> verdicts = experiment::paper_verdicts(kCampaign.string());
  const nlohmann::json summary = read_json(kCampaign / "summary.json");
  const nlohmann::json& printed = summary.at("figures");
  ASSERT_EQ(printed.size(), verdicts.size());
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const experiment::Verdict& v = verdicts[i];
    SCOPED_TRACE(fmt::format("{}: {}", v.section, v.claim));
    // Every section of the campaign is finished but the arms still computing, which say so.
    if (v.outcome == experiment::Outcome::NotRun)
      EXPECT_FALSE(fs::exists(kCampaign / v.source / "summary.json")) << v.source;
    const experiment::Figure row = experiment::verdict_figure(v);
    EXPECT_EQ(printed[i].at("name").get<std::string>(), row.name);
    EXPECT_EQ(printed[i].at("ours").get<std::string>(), row.ours);
    EXPECT_EQ(printed[i].at("note").get<std::string>(), row.note);
  }
}

// The README and docs/RESULTS.md open with the answer in five lines; they are the ones the campaign's files give
// now (as paper.html and summary.md show them).
TEST(CommittedCampaignVerdicts, TheReadmesAndTheReportsAnswerIsTheOneItsFilesGiveNow) {
  std::string expected;
  for (const std::string& line : experiment::paper_answer(experiment::paper_verdicts(kCampaign.string())))
    expected += "- " + line + "\n";
  for (const char* file : {"README.md", "docs/RESULTS.md"}) {
    SCOPED_TRACE(file);
    const std::string text = read_file((fs::path(SNAKEBOT_SOURCE_DIR) / file).string());
    const std::string open = "<!-- answer: results/full -->\n", close = "<!-- /answer -->";
    const auto from = text.find(open), to = text.find(close);
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    EXPECT_EQ(text.substr(from + open.size(), to - from - open.size()), expected);
  }
}

TEST(CommittedCampaignVerdicts, ThePageIsTheOneItsFilesGiveNow) {
  // paper.html, which the README links and docs/img/paper.png pictures, written again from the light files.
  const std::string committed = read_file((kCampaign / "paper.html").string());
  // The page names its commands with DIR as given (`snakebot report results/full/...`), so from the source
  // directory, as the campaign's command runs.
  const fs::path cwd = fs::current_path();
  fs::current_path(SNAKEBOT_SOURCE_DIR);
  const std::string now = experiment::paper_page_html("results/full");
  fs::current_path(cwd);
  ASSERT_FALSE(committed.empty());
  EXPECT_TRUE(now == committed) << "results/full/paper.html is not what `snakebot experiment paper --out "
                                   "results/full ...` writes now (compare paper_page_html's output)";
}

}  // namespace
}  // namespace snakebot
