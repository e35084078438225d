#pragma once
// The sections of `snakebot experiment paper`, one row each (docs/EXPERIMENTS.md "paper"): the one table that
// the campaign's runs, its page and its verdicts read. Adding a section is one entry and, if it grades a
// claim, its verdict rule (experiment/verdicts.h).
#include <optional>
#include <string>
#include <vector>

#include "core/config_choices.h"
#include "experiment/verdicts.h"

namespace snakebot::experiment {

struct Section {
  std::string name;         // DIR/NAME
  std::string experiment;   // the experiment it runs (experiments()); mostly its own name
  int run_order = 0;        // when `experiment paper` computes it: the sections whose gaits others read first
  std::string heading;      // as the paper numbers it
  std::string claim;        // what the paper does and says there
  std::optional<int> runs;  // the paper's number of runs, where it differs from the experiment's default
  std::vector<std::string> overrides;     // --set of its own, after the campaign's
  std::string plot;                       // its plot (DIR/NAME/...svg), or ""
  std::string plot_figure;                // the seed's figure that plot stands beside
  std::vector<std::string> gait_figures;  // which of the seed's gait figures to show for its best gait
  // Worlds to show the fittest sidewinding gait in, from above with the obstacles drawn (seed Figs. 8-11).
  std::vector<WorldKind> world_figures;
  bool tracks_per_run = false;     // the ground tracks of every run's best, small (seed Fig. 4b), with its class
  VerdictRule verdicts = nullptr;  // its rows of the paper's verdicts; none for a section that grades none
};

// In the page's order, the paper's: 3.1 sidewinding, forward, tunnel, head; 3.2; 3.3; then ours.
const std::vector<Section>& paper_sections();
// In the order `experiment paper` computes them.
std::vector<const Section*> sections_in_run_order();

// Every claim's verdict for the paper directory `dir`, section by section; a claim whose sections are not
// finished (no summary.json) is NotRun. Throws snakebot::UserError for a summary.json that is not one.
std::vector<Verdict> paper_verdicts(const std::string& dir);

}  // namespace snakebot::experiment
