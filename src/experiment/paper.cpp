// paper: the seed's Section 3 in one command — every experiment at its budget, in the paper's order, into
// DIR/NAME, then DIR/paper.html (experiment/paper_page.h) beside the seed's figures. The same command on a
// fresh clone continues from the light files a campaign keeps (docs/EXPERIMENTS.md "paper").
#include <fmt/format.h>

#include "experiment/experiment.h"
#include "experiment/experiments.h"
#include "experiment/paper_page.h"
#include "experiment/sections.h"
#include "experiment/verdicts.h"

namespace snakebot::experiment {
namespace {

ExperimentOptions section_options(const ExperimentOptions& paper, const Section& section) {
  ExperimentOptions o = paper;
  o.name = section.experiment;
  o.out = fmt::format("{}/{}", paper.out, section.name);
  o.runs = section.runs;
  o.overrides.insert(o.overrides.end(), section.overrides.begin(), section.overrides.end());
  const Experiment& e = experiment_named(section.experiment);
  if (e.from != FromDir::Refused) o.from = fmt::format("{}/sidewinding", paper.out);
  if (!e.takes_runs) o.runs.reset();
  // Options a section does not take keep their defaults, so that a section started by hand with the same
  // settings (`experiment sidewinding --out DIR/sidewinding`) is the paper's own and is continued.
  const ExperimentOptions defaults;
  if (!e.takes_world_seeds) o.world_seeds = defaults.world_seeds;
  if (!e.takes_grid_levels) o.grid_levels = defaults.grid_levels;
  o.command_line = fmt::format("{}   # its section {}", paper.command_line, section.name);
  o.keep_complete = true;
  return o;
}

// The paper's own summary: every verdict of the files in DIR now.
void fill_paper_summary(const ExperimentOptions& o, Summary& s) {
  s.paragraph(
      "The seed's Section 3 at the budget of each experiment's defaults (Table 1) unless --set says "
      "otherwise: sidewinding (10 runs), robustness (its gaits, 3 worlds of each kind), adaptation (k = 1, 2, 4, "
      "8, 4 runs each), forward and tunnel (10 runs each, as the seed's Figs. 5-6), head (4 runs), the serpenoid "
      "grid, and ours: sidewinding again under the seed's own setup (seed_literal) and adaptation again with a "
      "limp joint's hops not a launch (adaptation_limp_hops), and sidewinding again with rolling resistance "
      "(rolling_resistance). Each section is its own experiment directory "
      "(experiment/sections.cpp); paper.html sets them beside the seed.");
  const std::vector<Verdict> verdicts = paper_verdicts(o.out);
  std::string answer;
  for (const std::string& line : paper_answer(verdicts)) answer += "- " + line + "\n";
  s.paragraph("The answer:\n\n" + answer);
  for (const Verdict& v : verdicts) s.figure(verdict_figure(v));
}

// DIR/paper.html and DIR/summary.* as the files in DIR give them now: before hours of computing and after each
// section, so that a campaign interrupted (or committed) mid-way has a page and a summary true to its files.
void write_overview(const ExperimentOptions& o) {
  write_paper_page(o.out);
  Summary s(experiment_title(o));
  fill_paper_summary(o, s);
  finish_summary(s, o);
  s.write(o.out);
}

}  // namespace

void paper_experiment(const ExperimentOptions& o, const Config&, Summary& s) {
  write_overview(o);
  if (o.summarize_only) {
    fill_paper_summary(o, s);
    return;
  }
  for (const Section* section : sections_in_run_order()) {
    if (!o.quiet) fmt::print(stderr, "experiment paper: section {}\n", section->name);
    run_experiment(section_options(o, *section));
    write_overview(o);
  }
  fill_paper_summary(o, s);  // run_experiment finishes and writes it, as every experiment's
}

}  // namespace snakebot::experiment
