// sidewinding, forward, tunnel and head (seed Section 3.1): independent seeded GP runs of one task, their
// best gaits, convergence, and the comparisons the seed draws.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "experiment/experiments.h"
#include "experiment/gait_source.h"
#include "experiment/paper_figures.h"
#include "experiment/runs.h"
#include "experiment/serpenoid.h"
#include "experiment/verdicts.h"
#include "report/convergence.h"
#include "tasks/task.h"

namespace snakebot::experiment {
namespace {

std::vector<double> column(const std::vector<RunRecord>& runs, double RunRecord::*field) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(r.*field);
  return v;
}

std::vector<double> extra_column(const std::vector<RunRecord>& runs, const std::string& key) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (auto it = r.extra.find(key); it != r.extra.end()) v.push_back(it->second);
  return v;
}

Table runs_table(const std::vector<RunRecord>& runs, const std::string& experiment_dir) {
  std::set<std::string> extras;
  for (const auto& r : runs)
    for (const auto& [k, v] : r.extra) extras.insert(k);
  Table t{"runs",
          "Runs",
          {"run",
           "seed",
           "best_fitness",
           "best_generation",
           "generations",
           "stop",
           "heading_deg",
           "sidewinding",
           "joint_spread_rad",
           "cs_loop_up_d",
           "cs_loop_along_d",
           "cs_loop_ratio",
           "valid",
           "fitness_fine_step",
           "fitness_guarded",
           "valid_guarded",
           "flags_guarded",
           "seconds",
           "gait_class",
           "body_shape",
           "contacts",
           "bend_rad",
           "twist_rad",
           "reversals",
           "contact_share",
           "static_share",
           "rolling_share",
           "sliding_share",
           "track_angle_deg"},
          {}};
  t.columns.insert(t.columns.end(), extras.begin(), extras.end());
  for (const auto& r : runs) {
    std::vector<std::string> row = {std::filesystem::relative(r.dir, experiment_dir).string(),
                                    fmt::format("{}", r.seed),
                                    fixed(r.best, 3),
                                    fmt::format("{}", r.best_generation),
                                    fmt::format("{}", r.generations),
                                    r.stop,
                                    fixed(r.heading_deg, 1),
                                    r.heading_deg >= kSidewindingHeading ? "yes" : "no",
                                    fixed(r.joint_spread_rad, 3),
                                    fixed(r.cs_loop.up_diameters, 2),
                                    fixed(r.cs_loop.along_diameters, 2),
                                    fixed(r.cs_loop.ratio, 3),
                                    r.valid ? "yes" : "no",
                                    fixed(r.fine_step_fitness, 3),
                                    fixed(r.guarded.fitness, 3),
                                    r.guarded.trial.valid ? "yes" : "no",
                                    fmt::format("{}", fmt::join(r.guarded.trial.flags, " ")),
                                    fixed(r.seconds, 0),
                                    r.shape.name(),
                                    report::shape_name(r.shape.shape),
                                    report::contact_mode_name(r.shape.contacts),
                                    fixed(r.shape.bend_rad, 2),
                                    fixed(r.shape.twist_rad, 2),
                                    fixed(r.shape.reversals, 1),
                                    fixed(r.shape.contact_share, 2),
                                    fixed(r.shape.static_share, 2),
                                    fixed(r.shape.rolling_share, 2),
                                    fixed(r.shape.sliding_share, 2),
                                    fixed(r.shape.track_angle_deg, 1)};
    for (const auto& k : extras) row.push_back(r.extra.count(k) ? fixed(r.extra.at(k), 3) : "");
    t.rows.push_back(row);
  }
  return t;
}

// The mean best fitness of the sidewinding experiment in --from, for the comparisons the seed draws (read
// from its files: nothing is simulated again).
std::optional<Stats> sidewinding_baseline(const ExperimentOptions& o) {
  if (o.from.empty()) return std::nullopt;
  std::vector<double> best;
  for (const Gait& g : gaits_from(o.from)) {
    if (!g.config) continue;
    best.push_back(read_run(std::filesystem::path(g.genome_path).parent_path().string()).best);
  }
  if (best.empty()) return std::nullopt;
  return stats_of(best);
}

void compare_with_sidewinding(const ExperimentOptions& o, const Stats& ours, const char* paper_words, Summary& s) {
  const auto baseline = sidewinding_baseline(o);
  if (!baseline) {
    s.figure({"mean best / sidewinding mean best", "n/a", paper_words, "give --from DIR of a sidewinding experiment"});
    return;
  }
  s.figure({"sidewinding mean best fitness (--from)", mean_sd_range(*baseline), paper::kSidewindingFitness, o.from});
  s.figure({"mean best / sidewinding mean best", fixed(ours.mean / baseline->mean, 3), paper_words, ""});
}

// What every evolving experiment shows: its runs, their convergence and the figures common to the four.
struct Series {
  std::vector<RunRecord> runs;
  int count = 0;
  Stats best, heading;
  int sidewinders = 0;  // runs whose best has heading_deg >= kSidewindingHeading
};

// `paper_convergence`: where the paper shows the convergence of this experiment's runs; `paper_runs`: how
// many runs it made.
Series evolve_series(const ExperimentOptions& o, const Config& config, Summary& s, const char* paper_convergence,
                     const char* paper_runs) {
  Series series;
  series.count = o.runs.value_or(10);
  const int count = series.count;
  series.runs =
      run_series({.base = o.out + "/runs", .count = count, .config = config, .seed_genomes = "", .label = ""}, o);
  const std::vector<RunRecord>& runs = series.runs;

  std::vector<std::string> histories, labels;
  for (const auto& r : runs) {
    histories.push_back(r.dir + "/history.csv");
    labels.push_back(fmt::format("seed {}", r.seed));
  }
  report::write_convergence_svg(histories, o.out + "/convergence.svg",
                                {fmt::format("Fitness convergence, {} runs of {}", count, o.name), labels});

  series.best = stats_of(column(runs, &RunRecord::best));
  const Stats fine = stats_of(column(runs, &RunRecord::fine_step_fitness));
  series.heading = stats_of(column(runs, &RunRecord::heading_deg));
  std::vector<double> generations;
  int valid = 0;
  double seconds = 0;
  for (const auto& r : runs) {
    generations.push_back(r.generations);
    series.sidewinders += r.heading_deg >= kSidewindingHeading;
    valid += r.valid;
    seconds += r.seconds;
  }
  s.paragraph(
      fmt::format("{} independent GP runs (gp.seed {} .. {}), task `{}`, world `{}`; population {}, up to {} "
                  "generations. Convergence of every run: convergence.svg; each run's own report: "
                  "runs/run_NN/report.html.",
                  count, o.seed, o.seed + count - 1, config.fitness.task, config.world.name, config.gp.population,
                  config.gp.generations));
  s.figure({"runs", fmt::format("{}", count), paper_runs, ""});
  s.figure(
      {"best fitness per run", mean_sd_range(series.best), fmt::format("not given as a number ({})", paper_convergence),
       fmt::format("mean +- sd (min .. max); 100 = two body lengths per trial; {}", tasks::fitness_scope(config))});
  s.figure({fmt::format("best fitness at {} physics sub-steps", fine_step_config(config).physics.substeps),
            mean_sd_range(fine), "not in the seed",
            "the same gaits re-evaluated; a large drop means an integrator artefact"});
  s.figure({"valid best gaits", fmt::format("{}/{}", valid, count), "not in the seed", ""});
  int valid_guarded = 0;
  for (const auto& r : runs) valid_guarded += r.guarded.trial.valid;
  s.figure({"best gaits valid under our guards", fmt::format("{}/{}", valid_guarded, count), "not in the seed",
            "each best scored again with the defaults' measured part, confirming trial and launch rule (runs.csv "
            "fitness_guarded, flags_guarded); the same as the valid best gaits for a run made under them"});
  s.figure({"generations used", mean_sd_range(stats_of(generations), 1), "up to 31 (Table 1)", "incl. generation 0"});
  // Not this command's --threads: a campaign's runs may have been made by several commands, each with its own.
  s.figure({"wall time of the runs", fmt::format("{:.0f} s", seconds), "not in the seed",
            "the sum of their generations' seconds (history.csv), on a shared machine; compare ratios"});
  return series;
}

}  // namespace

void sidewinding_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const Series series = evolve_series(o, config, s, "Fig. 3a", "10");
  const std::vector<RunRecord>& runs = series.runs;
  const int count = series.count, sidewinders = series.sidewinders;
  s.figure({"runs whose best sidewinds (heading_deg >= 60)", fmt::format("{}/{}", sidewinders, count),
            paper::kSidewindingRuns, "heading: angle of the displacement to the initial long axis"});
  s.figure({"heading_deg of the best gaits", mean_sd_range(series.heading, 1), "~90 (sidewinding)", ""});
  int rolling = 0;
  for (const auto& r : runs) rolling += r.heading_deg >= kSidewindingHeading && r.joint_spread_rad < kUnisonSpread;
  s.figure({"...of which every joint is commanded in unison (from the commands)",
            fmt::format("{}/{}", rolling, sidewinders), "not in the seed (Fig. 4: \"a rolling helix\")",
            fmt::format("joint_spread_rad < {} (runs.csv; docs/EXPERIMENTS.md)", kUnisonSpread)});
  std::map<std::string, int> classes;
  for (const auto& r : runs)
    if (r.heading_deg >= kSidewindingHeading) ++classes[r.shape.name()];
  std::vector<std::string> class_counts;
  for (const auto& [name, n] : classes) class_counts.push_back(fmt::format("{} {}", n, name));
  s.figure({"...their gait classes, measured from the recording",
            class_counts.empty() ? "none" : fmt::format("{}", fmt::join(class_counts, ", ")),
            "\"a rolling helix\" (Sec. 3.1, Fig. 4)",
            "body shape and contacts of the best's trial (runs.csv gait_class; docs/EXPERIMENTS.md \"Gait shape\")"});
  std::vector<double> loop_ratio, loop_up;
  for (const auto& r : runs) loop_ratio.push_back(r.cs_loop.ratio), loop_up.push_back(r.cs_loop.up_diameters);
  s.figure({"central segment's loop around the centre of mass, up / along", mean_sd_range(stats_of(loop_ratio), 3),
            "\"circle-like\" (Fig. 4a)",
            "second half of the trial; ~1 = a circle, ~0 = a flat loop (runs.csv cs_loop_*)"});
  s.figure({"central segment's loop, height (diameters)", mean_sd_range(stats_of(loop_up), 2),
            "not given as a number (Fig. 4a)", "max - min of its height relative to the centre of mass"});
  const SerpenoidSearch serpenoid = tune_serpenoid(config, o.grid_levels, o.threads, o.out + "/serpenoid");
  const double tuned = serpenoid.tuned_score();
  const Stats& best = series.best;
  s.figure({"tuned serpenoid fitness (best human design)", fixed(tuned), paper::kSerpenoid,
            fmt::format("grid of {} points, serpenoid/best.xml", serpenoid.grid.size())});
  s.figure(
      {"evolved mean best / tuned serpenoid", tuned > 0 ? fixed(best.mean / tuned, 3) : "n/a", paper::kSerpenoid, ""});
  s.figure(
      {"evolved max best / tuned serpenoid", tuned > 0 ? fixed(best.max / tuned, 3) : "n/a", paper::kSerpenoid, ""});
  s.table(runs_table(runs, o.out));
}

void forward_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const Series series = evolve_series(o, config, s, "Fig. 5", "10");
  s.figure(
      {"heading_deg of the best gaits", mean_sd_range(series.heading, 1), "forward (~0)", "0 = along the long axis"});
  compare_with_sidewinding(o, series.best, paper::kForward, s);
  s.table(runs_table(series.runs, o.out));
}

void tunnel_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const Series series = evolve_series(o, config, s, "Fig. 6a", "10");
  const std::vector<RunRecord>& runs = series.runs;
  const Stats inside = stats_of(extra_column(runs, "tunnel_inside_velocity"));
  const Stats after = stats_of(extra_column(runs, "tunnel_after_velocity"));
  int over = 0;
  for (double v : extra_column(runs, "tunnel_over_wall")) over += v > 0;
  s.figure(
      {"velocity inside the tunnel (units/s)", mean_sd_range(inside, 3), "fast (Fig. 6b)", "tunnel_inside_velocity"});
  s.figure({"velocity after clearing it (units/s)", mean_sd_range(after, 3), paper::kTunnelAfter,
            fmt::format("tunnel_after_velocity, {} of {} runs left the tunnel", after.n, series.count)});
  // The drop of the runs that left, after over inside of the same runs, as the paper's verdict: the inside
  // velocity of runs that never left is not the one anything dropped from.
  std::vector<TunnelVelocities> velocities;
  for (const RunRecord& r : runs) {
    const auto after_it = r.extra.find("tunnel_after_velocity");
    velocities.push_back({r.extra.count("tunnel_inside_velocity") ? r.extra.at("tunnel_inside_velocity") : 0,
                          after_it == r.extra.end() ? std::nullopt : std::optional<double>(after_it->second)});
  }
  const std::optional<double> drop = tunnel_drop(velocities);
  s.figure({"after / inside, runs that left", drop ? fixed(*drop, 3) : "n/a", paper::kTunnelAfter,
            "their mean velocity after over their mean velocity inside (tunnel_drop)"});
  s.figure({"best gaits that climbed over a wall", fmt::format("{}/{}", over, series.count), "not in the seed", ""});
  compare_with_sidewinding(o, series.best, paper::kTunnelVsSidewinding, s);
  s.table(runs_table(runs, o.out));
}

void head_experiment(const ExperimentOptions& o, const Config& config, Summary& s) {
  const Series series = evolve_series(o, config, s, "Fig. 7", "not stated");
  const std::vector<RunRecord>& runs = series.runs;
  const Stats diam = stats_of(extra_column(runs, "head_elevation_diameters"));
  const Stats pct = stats_of(extra_column(runs, "head_elevation_pct_length"));
  const Stats drift = stats_of(extra_column(runs, "head_drift"));
  s.figure(
      {"head elevation, best run (diameters)", fixed(diam.max), paper::kHeadDiameters, "mean over the final 20 %"});
  s.figure({"head elevation per run (diameters)", mean_sd_range(diam), paper::kHeadDiameters, ""});
  s.figure({"head elevation, best run (% of length)", fixed(pct.max, 1), paper::kHeadPercent, ""});
  s.figure({"centre-of-mass drift (units)", mean_sd_range(drift, 3), "\"standstill\"", "head_drift"});
  s.table(runs_table(runs, o.out));
}

}  // namespace snakebot::experiment
