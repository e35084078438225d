// Tests for tasks/evaluate.cpp through `snakebot eval` (cli/cmd_eval.cpp): a REGRESSION PIN OF THE DOCS.
// Every figure below is one the documentation prints for a command, checked to the precision it is printed
// at, so that a change which moves a documented number fails here and the doc is updated with it (or the
// change is reconsidered). These are not claims about what a gait should do — those are the behavioural
// tests (tasks/task_test.cpp, the trial and world tests) — only that the docs say what the code gives:
//   README.md "Shipped genomes"; docs/TASKS.md "The shipped genomes under each task", its head posture
//   and its whole-trial figure; docs/RESULTS.md "The gaits at the defaults"; docs/WORLDS.md "The shipped
//   sidewinder in each world" (world seed 1, every row; the burial row's 80 settling boxes cost 15-30 s;
//   not the seeds 2-5 means or the wall times).
// Measured 2026-12-15 with the defaults of configs/default.toml (physics.substeps = 5). One ctest case per
// command, a trial or two each.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "support/run_cli.h"

namespace snakebot {
namespace {

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/genomes/";

// docs/WORLDS.md's table is measured with the seed's plain fitness, at 10 sub-steps, launch judged in the trial.
const std::string kWorldsTable =
    " --set fitness.measure_from=0 --set fitness.confirm_finer=0 --set physics.substeps=10"
    " --set validity.launch_world=trial";

struct Figure {
  std::string key;       // a field of `eval --json`, or extra.NAME
  int decimals;          // as the doc prints it
  std::string expected;  // the doc's text; "absent" for an extra the doc says the trial does not have
};

struct DocumentedCommand {
  std::string name;  // the ctest case: DocumentedFigures.Match/NAME
  std::string where;
  std::string args;  // after `snakebot eval`
  std::vector<Figure> figures;
};

const std::vector<DocumentedCommand>& documented() {
  // A table, one command a row, kept as written:
  // clang-format off
  static const std::vector<DocumentedCommand> table = {
      {"sidewinder", "README.md, docs/TASKS.md, docs/RESULTS.md", "sidewinding.xml",
       {{"fitness", 2, "58.79"}, {"heading_deg", 1, "71.8"}, {"velocity", 3, "0.721"},
        {"extra.fitness_first", 2, "58.79"}, {"extra.fitness_confirm", 2, "59.09"}}},
      {"sidewinder_forward_task", "docs/TASKS.md", "sidewinding.xml --task forward", {{"fitness", 2, "17.18"}}},
      {"forward_forward_task", "docs/TASKS.md", "forward.xml --task forward",
       {{"fitness", 2, "4.55"}, {"heading_deg", 1, "26.4"}, {"extra.fitness_first", 2, "4.55"},
        {"extra.fitness_confirm", 2, "5.10"}}},
      {"sidewinder_tunnel", "docs/TASKS.md", "sidewinding.xml --world tunnel --task tunnel",
       {{"fitness", 2, "10.23"}, {"extra.tunnel_inside_velocity", 3, "0.141"}, {"extra.tunnel_exit_s", 1, "absent"}}},
      {"forward_tunnel", "docs/TASKS.md", "forward.xml --world tunnel --task tunnel",
       {{"fitness", 2, "3.87"}, {"extra.tunnel_inside_velocity", 3, "0.068"}}},
      {"sidewinder_short_tunnel", "docs/TASKS.md",
       "sidewinding.xml --world tunnel --task tunnel --set world.tunnel_length_bodies=0.3",
       {{"fitness", 2, "11.82"}, {"extra.tunnel_exit_s", 1, "5.7"}, {"extra.tunnel_inside_velocity", 3, "0.158"},
        {"extra.tunnel_after_velocity", 3, "0.160"}}},
      {"head_posture", "docs/TASKS.md (the table and the head task's command)", "head.xml --task head",
       {{"fitness", 2, "59.98"}, {"extra.head_elevation_diameters", 3, "2.241"},
        {"extra.head_elevation_pct_length", 3, "14.942"}, {"extra.head_drift", 3, "0.177"}}},
      {"sidewinder_head_task", "docs/TASKS.md", "sidewinding.xml --task head", {{"fitness", 2, "0.00"}}},
      {"sidewinder_whole_trial", "docs/TASKS.md (the seed's definition)",
       "sidewinding.xml --set fitness.measure_from=0 --set fitness.confirm_finer=0", {{"fitness", 2, "54.04"}}},
      {"evolved_sidewinder", "README.md, docs/RESULTS.md", "evolved_sidewinding.xml",
       {{"fitness", 2, "87.06"}, {"heading_deg", 1, "79.9"}, {"velocity", 3, "1.036"}}},
      {"world_flat", "docs/WORLDS.md", "sidewinding.xml" + kWorldsTable,
       {{"fitness", 2, "53.97"}, {"distance", 3, "6.477"}, {"heading_deg", 1, "72.6"}}},
      {"world_boxes", "docs/WORLDS.md", "sidewinding.xml --world boxes" + kWorldsTable,
       {{"fitness", 2, "11.12"}, {"distance", 3, "1.334"}, {"heading_deg", 1, "9.9"}}},
      {"world_burial", "docs/WORLDS.md", "sidewinding.xml --world burial" + kWorldsTable,
       {{"fitness", 2, "9.73"}, {"distance", 3, "1.168"}, {"heading_deg", 1, "6.9"}}},
      {"world_rugged", "docs/WORLDS.md", "sidewinding.xml --world rugged" + kWorldsTable,
       {{"fitness", 2, "35.26"}, {"distance", 3, "4.231"}, {"heading_deg", 1, "75.8"}}},
      {"world_pen", "docs/WORLDS.md", "sidewinding.xml --world pen" + kWorldsTable,
       {{"fitness", 2, "9.88"}, {"distance", 3, "1.186"}, {"heading_deg", 1, "7.1"}}},
      {"world_tunnel", "docs/WORLDS.md", "sidewinding.xml --world tunnel" + kWorldsTable,
       {{"fitness", 2, "11.37"}, {"distance", 3, "1.364"}, {"heading_deg", 1, "3.5"}}},
  };
  // clang-format on
  return table;
}

// The value of `key` in eval's JSON, printed at `decimals`; "absent" when an extra is not there.
std::string printed(const nlohmann::json& result, const std::string& key, int decimals) {
  const nlohmann::json* at = &result;
  if (key.starts_with("extra.")) {
    const auto& extra = result.at("extra");
    const std::string name = key.substr(6);
    if (!extra.contains(name)) return "absent";
    at = &extra.at(name);
  } else {
    at = &result.at(key);
  }
  return fmt::format("{:.{}f}", at->get<double>(), decimals);
}

// How gtest names a case's parameter in its output: the command.
void PrintTo(const DocumentedCommand& c, std::ostream* os) { *os << "eval " << c.args; }

class DocumentedFigures : public ::testing::TestWithParam<DocumentedCommand> {};

TEST_P(DocumentedFigures, Match) {
  const DocumentedCommand& c = GetParam();
  const test::CliRun r = test::run_snakebot("eval " + kGenomes + c.args + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json result = nlohmann::json::parse(r.out);
  EXPECT_TRUE(result.at("valid").get<bool>());
  for (const Figure& f : c.figures)
    EXPECT_EQ(printed(result, f.key, f.decimals), f.expected)
        << "snakebot eval genomes/" << c.args << ": " << f.key << " as " << c.where << " prints it";
}

INSTANTIATE_TEST_SUITE_P(, DocumentedFigures, ::testing::ValuesIn(documented()),
                         [](const ::testing::TestParamInfo<DocumentedCommand>& info) { return info.param.name; });

}  // namespace
}  // namespace snakebot
