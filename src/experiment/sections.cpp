#include "experiment/sections.h"

#include <algorithm>

#include "experiment/summary_tables.h"
#include "sim/worlds/layout.h"

namespace snakebot::experiment {

const std::vector<Section>& paper_sections() {
  // The seed's plain fitness: the whole trial's velocity, one trial, and no launch rule (the seed has none).
  static const std::vector<std::string> kSeedsOwnSetup = {"fitness.measure_from=0", "fitness.confirm_finer=0",
                                                          "validity.max_airborne_s=1000000",
                                                          "validity.max_com_rise_diameters=1000000"};
  static const std::vector<Section> sections = {
      {.name = "sidewinding",
       .experiment = "sidewinding",
       .run_order = 0,
       .heading = "3.1 Sidewinding under any-direction fitness",
       .claim = "The seed evolves the fastest gait in any direction (Table 1 budget): all 10 runs converge to "
                "sidewinding (Fig. 3), whose central segment moves on a circle-like loop around the centre of mass "
                "— a rolling helix (Fig. 4a) — leaving parallel ground traces (Fig. 4b).",
       .plot = "convergence.svg",
       .plot_figure = "3a",
       .gait_figures = {"top_view", "cs_around_cm", "ground_contacts", "front_view"},
       .tracks_per_run = true,
       .verdicts = sidewinding_verdicts},
      {.name = "forward",
       .experiment = "forward",
       .run_order = 4,
       .heading = "3.1 Forward locomotion only",
       .claim = "Fitness counting only the forward direction: the evolved gaits are \"much inferior\" to sidewinding "
                "(Fig. 5).",
       .runs = 10,  // the seed's Fig. 5a: 10 runs
       .plot = "convergence.svg",
       .plot_figure = "5a",
       .gait_figures = {"top_view"},
       .verdicts = forward_verdicts},
      {.name = "tunnel",
       .experiment = "tunnel",
       .run_order = 5,
       .heading = "3.1 Locomotion in a tunnel",
       .claim = "Forward fitness in a tunnel three diameters wide: superior to forward, comparable to sidewinding; the "
                "velocity \"drops dramatically\" once the body clears the tunnel (Fig. 6).",
       .runs = 10,  // the seed's Fig. 6a: 10 runs
       .plot = "convergence.svg",
       .plot_figure = "6a",
       .gait_figures = {"top_view"},
       .verdicts = tunnel_verdicts},
      {.name = "head",
       .experiment = "head",
       .run_order = 7,
       .heading = "3.1 Head elevation",
       .claim = "A standstill posture holding the head as high as it can: about 3 diameters, 20 % of the length "
                "(Fig. 7).",
       .runs = 4,  // the seed shows one posture; four runs give the best and its spread
       .plot = "convergence.svg",
       .gait_figures = {"front_view", "top_view", "side_view"},
       .verdicts = head_verdicts},
      {.name = "robustness",
       .experiment = "robustness",
       .run_order = 1,
       .heading = "3.2 Robustness",
       .claim = "The evolved sidewinders, unchanged, in worlds of boxes, burial, rugged terrain and a pen keep 60–80 % "
                "of their flat-ground velocity on average (Figs. 8–11).",
       .world_figures = sim::obstacle_worlds(),
       .verdicts = robustness_verdicts},
      {.name = "adaptation",
       .experiment = "adaptation",
       .run_order = 2,
       .heading = "3.3 Adaptation to damage",
       .claim = "With 1, 2, 4, 8 joints dead, evolution seeded with the healthy gaits recovers 100 % (by generation "
                "25), 94 %, 77 % and 64 % of the healthy velocity (Fig. 12a).",
       .plot = "recovery.svg",
       .plot_figure = "12a",
       .verdicts = adaptation_verdicts},
      {.name = "adaptation_limp_hops",
       .experiment = "adaptation",
       .run_order = 6,
       .heading = "3.3 Adaptation to damage, a limp joint's hops not a launch",
       .claim = "Ours: the adaptation section again, with the launch rule judging a damaged body by what its "
                "controller does (validity.launch_damage=controller): a flight of the limp body is a launch only if "
                "the same controller flies with the damaged joints frozen straight or with them working. A limp "
                "joint lets the campaign's healthy gaits hop; a bounding or flying controller flies in one of the "
                "two.",
       .overrides = {"validity.launch_damage=controller"},
       .plot = "recovery.svg",
       .plot_figure = "12a",
       .verdicts = adaptation_limp_hops_verdicts},
      {.name = "serpenoid",
       .experiment = "serpenoid",
       .run_order = 8,
       .heading = "The human design",
       .claim = "Not in the seed (its motivation, Section 1: an automated design better than a human's). A grid of "
                "compound serpenoid sidewinders, scored as evolved gaits are."},
      {.name = "seed_literal",
       .experiment = "sidewinding",
       .run_order = 3,
       .heading = "3.1 Sidewinding under the seed's own setup",
       .claim = "Ours, to show what the seed's setup gives in our model: the sidewinding section again with the "
                "seed's plain fitness (the whole trial's velocity, one trial, no launch rule: fitness.measure_from=0, "
                "fitness.confirm_finer=0, validity.max_airborne_s and max_com_rise_diameters unbounded), each best "
                "gait's shape measured as the sidewinding section's.",
       .overrides = kSeedsOwnSetup,
       .plot = "convergence.svg",
       .plot_figure = "3a",
       .gait_figures = {"top_view", "ground_contacts"},
       .tracks_per_run = true,
       .verdicts = seed_literal_verdicts},
      {.name = "rolling_resistance",
       .experiment = "sidewinding",
       .run_order = 9,
       .heading = "3.1 Sidewinding with rolling resistance",
       .claim = "Ours, a question about our model: the sidewinding section again with rolling resistance on every "
                "contact (contact.rolling_resistance=0.015, a rubber-skinned segment on a hard floor, chosen from "
                "tyre tables before any run; docs/MODEL.md). Without it each sphere is a free wheel, and the "
                "campaign's fastest gaits roll on them; this says which gaits evolution finds when rolling costs.",
       .overrides = {"contact.rolling_resistance=0.015"},
       .plot = "convergence.svg",
       .plot_figure = "3a",
       .gait_figures = {"top_view", "ground_contacts"},
       .tracks_per_run = true,
       .verdicts = rolling_resistance_verdicts},
  };
  return sections;
}

std::vector<const Section*> sections_in_run_order() {
  std::vector<const Section*> order;
  for (const Section& s : paper_sections()) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const Section* a, const Section* b) { return a->run_order < b->run_order; });
  return order;
}

std::vector<Verdict> paper_verdicts(const std::string& dir) {
  const SectionTables tables(dir);
  std::vector<Verdict> out;
  for (const Section& s : paper_sections()) {
    if (!s.verdicts) continue;
    const std::size_t first = out.size();
    s.verdicts(tables, out);
    for (std::size_t i = first; i < out.size(); ++i) out[i].source = s.name;
  }
  return out;
}

}  // namespace snakebot::experiment
