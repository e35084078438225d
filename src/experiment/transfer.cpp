// transfer (ours; issue 15): whether an evolved gait is a property of the body or of the simulator it was
// evolved in. Every gait of --from is scored under its own run's configuration in the engine it was evolved
// in and in the other one (physics.engine = "ode" | "mujoco", docs/MODEL.md "MuJoCo"), with the same task,
// world, damage and scoring; what it keeps of its fitness, how its heading changes, and whether it still
// sidewinds. The seed evolves and judges in ODE alone.
#include "experiment/transfer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/parallel_trials.h"
#include "experiment/runs.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot::experiment {
namespace {

// The gait's own run configuration (when it has one), the experiment's --config files and --set values,
// then the engine (unless none: the one the gait was evolved in).
Config engine_config(const ExperimentOptions& o, const Gait& g, std::optional<Engine> engine) {
  std::vector<std::string> overrides = o.overrides;
  if (engine) overrides.push_back(fmt::format("physics.engine=\"{}\"", *engine));
  return gait_config(g, o.config_files, overrides);
}

}  // namespace

std::string gait_kind(const sim::TrialResult& r, double joint_spread_rad) {
  if (!r.valid) return "invalid: " + (r.flags.empty() ? std::string("?") : r.flags.front());
  if (r.heading_deg < kSidewindingHeading) return "not sideways";
  return joint_spread_rad < kUnisonSpread ? "rolling arc" : "sidewinding";
}

// Headings are measured from the body's rest axis.
double heading_change_deg(double home_deg, double other_deg) {
  return std::fmod(other_deg - home_deg + 540.0, 360.0) - 180.0;
}

Transfer transfer_of(const gp::Score& home, const gp::Score& other, double joint_spread_rad) {
  Transfer t;
  t.home_kind = gait_kind(home.trial, joint_spread_rad);
  t.other_kind = gait_kind(other.trial, joint_spread_rad);
  t.moves = home.trial.valid && home.fitness >= kMovingFitness;
  if (t.moves) {
    t.kept_pct = 100.0 * other.fitness / home.fitness;
    if (other.trial.valid) t.heading_change_deg = heading_change_deg(home.trial.heading_deg, other.trial.heading_deg);
  }
  return t;
}

void TransferTotals::add(const Transfer& t) {
  if (!t.moves) return;
  ++scored;
  kept_pct.push_back(*t.kept_pct);
  if (t.heading_change_deg) heading_change.push_back(std::abs(*t.heading_change_deg));
  same_kind += t.home_kind == t.other_kind;
  if (t.home_kind == "sidewinding") {
    ++home_sidewinders;
    still_sidewinding += t.other_kind == "sidewinding";
  }
}

void transfer_experiment(const ExperimentOptions& o, const Config&, Summary& s) {
  const std::vector<Gait> gaits = gaits_from(o.from);
  struct Job {
    std::size_t gait;
    bool home;  // the engine it was evolved in
    Config config;
  };
  std::vector<gp::Genome> genomes;
  std::vector<Engine> home_engine;
  std::vector<double> spread;
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    genomes.push_back(gp::read_genome_file(gaits[i].genome_path));
    const Config home = engine_config(o, gaits[i], std::nullopt);
    home_engine.push_back(home.physics.engine);
    spread.push_back(joint_spread(home, gaits[i].genome_path));
    jobs.push_back({i, true, home});
    jobs.push_back({i, false, engine_config(o, gaits[i], other_engine(home.physics.engine))});
  }
  std::vector<std::function<gp::Score()>> trials;
  for (const auto& j : jobs)
    trials.push_back([&j, &genomes] { return tasks::scored_trial(j.config, genomes[j.gait]); });
  const auto results = run_trials(trials, o.threads);

  Table t{"transfer",
          "Each gait in the engine it was evolved in (home) and in the other: guarded fitness (ours: second half, "
          "confirming trial), whole-trial velocity, heading, kind; kept = other / home fitness",
          {"gait", "home", "home_fitness", "other_fitness", "kept_pct", "home_velocity", "other_velocity",
           "home_heading_deg", "other_heading_deg", "heading_change_deg", "home_kind", "other_kind", "joint_spread_rad",
           "lower_of_both"},
          {}};
  TransferTotals totals;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    const gp::Score& hs = results[2 * i];
    const gp::Score& xs = results[2 * i + 1];
    const sim::TrialResult& h = hs.trial;
    const sim::TrialResult& x = xs.trial;
    const Transfer tr = transfer_of(hs, xs, spread[i]);
    totals.add(tr);
    const std::string kept_cell = tr.kept_pct ? fixed(*tr.kept_pct, 1) : "n/a";
    const std::string change_cell = tr.heading_change_deg ? fixed(*tr.heading_change_deg, 1) : "n/a";
    t.rows.push_back({gaits[i].name, fmt::format("{}", home_engine[i]), fixed(hs.fitness, 3), fixed(xs.fitness, 3),
                      kept_cell, fixed(h.velocity, 4), fixed(x.velocity, 4), fixed(h.heading_deg, 1),
                      fixed(x.heading_deg, 1), change_cell, tr.home_kind, tr.other_kind, fixed(spread[i], 3),
                      fixed(std::min(hs.fitness, xs.fitness), 3)});
  }
  if (totals.scored == 0) throw UserError(fmt::format("--from {}: none of its gaits moves in its own engine", o.from));

  const auto count = [&](Engine engine) { return std::count(home_engine.begin(), home_engine.end(), engine); };
  s.paragraph(fmt::format(
      "{} gaits from {} ({} evolved in ODE, {} in MuJoCo), each scored under its own run's configuration in the "
      "engine it was evolved in and in the other, with the same task, world, damage and scoring (the guarded "
      "fitness: second half of the trial, the lower of two step sizes). The MuJoCo engine and its calibration "
      "are docs/MODEL.md \"MuJoCo\". A gait that keeps its fitness and its kind in the other engine is a "
      "property of the body; one that does not is an artefact of its simulator. \"lower of both\" is the "
      "fitness a run would see if every trial were confirmed in the other engine as well.",
      gaits.size(), o.from, count(Engine::Ode), count(Engine::Mujoco)));
  s.figure({fmt::format("gaits (moving in their own engine: fitness >= {:g})", kMovingFitness),
            fmt::format("{} ({})", gaits.size(), totals.scored), "the seed evolves and judges in ODE only", ""});
  s.figure({"fitness kept in the other engine (%)", mean_sd_range(stats_of(totals.kept_pct), 1),
            "not measured (ODE only)", "other / home guarded fitness, over the moving gaits"});
  s.figure({"heading change (deg, absolute)",
            totals.heading_change.empty() ? "n/a" : mean_sd_range(stats_of(totals.heading_change), 1),
            "not measured (ODE only)", "over the moving gaits valid in both engines"});
  s.figure({"same kind in both engines", fmt::format("{}/{}", totals.same_kind, totals.scored),
            "not measured (ODE only)",
            "kinds: sidewinding, rolling arc, not sideways (heading < 60 deg), invalid (with its rule)"});
  s.figure({"sidewinders that still sidewind in the other engine",
            fmt::format("{}/{}", totals.still_sidewinding, totals.home_sidewinders), "not measured (ODE only)",
            "heading >= 60 deg and not a rolling arc, in both"});
  s.table(t);
}

}  // namespace snakebot::experiment
