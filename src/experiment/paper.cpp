// paper: the seed's Section 3 in one command — every experiment at its budget, in the paper's order, into
// DIR/NAME, then DIR/paper.html (experiment/paper_page.h) beside the seed's figures. The same command on a
// fresh clone continues from the light files a campaign keeps (docs/EXPERIMENTS.md "paper").
#include <fmt/format.h>

#include "experiment/experiment.h"
#include "experiment/experiments.h"
#include "experiment/paper_page.h"
#include "experiment/verdicts.h"

namespace snakebot::experiment {
namespace {

// The seed's run counts where they differ from an experiment's own default (issue 12: 4 runs each of the
// secondary tasks; sidewinding 10 and adaptation 4 per damage level are the defaults).
std::optional<int> paper_runs(const std::string& section) {
  if (section == "forward" || section == "tunnel" || section == "head") return 4;
  return std::nullopt;
}

ExperimentOptions section_options(const ExperimentOptions& paper, const std::string& section) {
  ExperimentOptions o = paper;
  o.name = section;
  o.out = fmt::format("{}/{}", paper.out, section);
  o.runs = paper_runs(section);
  const Experiment& e = experiment_named(section);
  if (e.from != FromDir::Refused) o.from = fmt::format("{}/sidewinding", paper.out);
  if (!e.takes_runs) o.runs.reset();
  // Options a section does not take keep their defaults, so that a section started by hand with the same
  // settings (`experiment sidewinding --out DIR/sidewinding`) is the paper's own and is continued.
  const ExperimentOptions defaults;
  if (!e.takes_world_seeds) o.world_seeds = defaults.world_seeds;
  if (!e.takes_grid_levels) o.grid_levels = defaults.grid_levels;
  o.command_line = fmt::format("{}   # its section {}", paper.command_line, section);
  o.keep_complete = true;
  return o;
}

}  // namespace

void paper_experiment(const ExperimentOptions& o, const Config&, Summary& s) {
  write_paper_page(o.out);  // what is already there, before hours of computing
  for (const std::string& section : paper_sections()) {
    if (!o.quiet) fmt::print(stderr, "experiment paper: section {}\n", section);
    run_experiment(section_options(o, section));
    write_paper_page(o.out);
  }
  s.paragraph(
      "The seed's Section 3 at the budget of each experiment's defaults (Table 1) unless --set says "
      "otherwise: sidewinding (10 runs), robustness (its gaits, 3 worlds of each kind), adaptation (k = 1, 2, 4, "
      "8, 4 runs each), forward, tunnel and head (4 runs each), the serpenoid grid. Each section is its own "
      "experiment directory; paper.html sets them beside the seed.");
  const std::vector<Verdict> verdicts = paper_verdicts(o.out);
  std::string answer;
  for (const std::string& line : paper_answer(verdicts)) answer += "- " + line + "\n";
  s.paragraph("The answer:\n\n" + answer);
  for (const Verdict& v : verdicts) s.figure(verdict_figure(v));
}

}  // namespace snakebot::experiment
