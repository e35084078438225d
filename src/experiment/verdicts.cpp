#include "experiment/verdicts.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"
#include "experiment/paper_figures.h"
#include "experiment/runs.h"
#include "experiment/summary.h"
#include "experiment/summary_tables.h"

namespace snakebot::experiment {
namespace {

// A column's numbers, its empty and "n/a" cells left out; with `keep`, only the rows it accepts.
std::vector<double> numbers(const SummaryTable& t, const std::string& column,
                            const std::function<bool(std::size_t)>& keep = {}) {
  std::vector<double> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!keep || keep(i))
      if (auto v = t.number(i, column)) out.push_back(*v);
  return out;
}

// A cell holding one number per run, separated by spaces (adaptation's per-run recoveries).
std::vector<double> number_list(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string word; in >> word;)
    if (auto v = parse_double(word)) out.push_back(*v);
  return out;
}

// The figure, its n and its bootstrap interval under `statistic`, graded by the one rule.
void grade_sample(Verdict& v, const std::vector<double>& values, const Statistic& statistic,
                  const std::function<Outcome(double)>& grade) {
  v.n = static_cast<int>(values.size());
  v.interval = bootstrap_interval(values, statistic);
  v.outcome = grade_interval(*v.interval, grade);
}

// A count of runs: exact binomial interval of the share, graded by the one rule.
void grade_count(Verdict& v, int count, int runs, double reproduced_at, double partly_at) {
  v.n = runs;
  v.ours = fmt::format("{}/{}", count, runs);
  v.interval = binomial_interval(count, runs);
  v.outcome = grade_interval(*v.interval, [&](double p) { return grade_at_least(p, reproduced_at, partly_at); });
}

Verdict verdict(std::string section, std::string claim, Test test) {
  Verdict v;
  v.section = std::move(section), v.claim = std::move(claim), v.test = test;
  return v;
}

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Reproduced: return "reproduced";
    case Outcome::Partly: return "partly";
    case Outcome::Not: return "not reproduced";
    case Outcome::Inconclusive: return "inconclusive";
    case Outcome::NotMeasured: return "not measured";
    case Outcome::NotRun: return "not run yet";
  }
  return "?";
}

const char* test_name(Test t) { return t == Test::Seed ? "the seed's" : "ours"; }

std::string Verdict::interval_text() const {
  if (!interval) return "";
  return fmt::format("{} .. {}", fixed(interval->low, decimals), fixed(interval->high, decimals));
}

Outcome grade_at_least(double value, double reproduced_at, double partly_at) {
  return value >= reproduced_at ? Outcome::Reproduced : value >= partly_at ? Outcome::Partly : Outcome::Not;
}

Outcome grade_at_most(double value, double reproduced_at, double partly_at) {
  return value <= reproduced_at ? Outcome::Reproduced : value <= partly_at ? Outcome::Partly : Outcome::Not;
}

std::optional<double> tunnel_drop(const std::vector<TunnelVelocities>& runs) {
  double inside = 0, after = 0;
  for (const TunnelVelocities& r : runs)
    if (r.after) inside += r.inside, after += *r.after;
  if (inside <= 0) return std::nullopt;
  return after / inside;  // the runs' means: the same count divides both sums
}

namespace {

// The heading-only test of the seed's definition ("predominantly perpendicular").
bool sideways(const SummaryTable& runs, std::size_t i) { return runs.text(i, "sidewinding") == "yes"; }

// The share of a runs table's runs that sidewind, with the measured classes of those that do.
Verdict sidewinding_count(const std::optional<SummaryTable>& runs, std::string claim, std::string rule) {
  Verdict v = verdict("3.1 sidewinding", std::move(claim), Test::Seed);
  v.rule = std::move(rule);
  if (runs && runs->size() > 0) {
    int count = 0;
    std::map<std::string, int> classes;
    for (std::size_t i = 0; i < runs->size(); ++i)
      if (sideways(*runs, i)) {
        ++count;
        if (runs->has("gait_class")) ++classes[runs->text(i, "gait_class")];
      }
    grade_count(v, count, static_cast<int>(runs->size()), 0.9, 0.5);
    if (!classes.empty()) {
      std::vector<std::string> parts;
      for (const auto& [name, n] : classes) parts.push_back(fmt::format("{} {}", n, name));
      v.ours += fmt::format(" (measured: {})", fmt::join(parts, ", "));
    }
  }
  return v;
}

std::vector<double> best_fitness(const std::optional<SummaryTable>& runs) {
  return runs && runs->size() > 0 ? numbers(*runs, "best_fitness") : std::vector<double>{};
}

double ratio_of_means(std::span<const double> a, std::span<const double> b) { return mean_of(a) / mean_of(b); }

}  // namespace

void sidewinding_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  const auto sidewinding = tables.table("sidewinding", "runs");
  const bool side_done = sidewinding && sidewinding->size() > 0;
  const auto sideways = [&](std::size_t i) { return experiment::sideways(*sidewinding, i); };

  out.push_back(sidewinding_count(
      sidewinding,
      "sidewinding (\"locomotion predominantly perpendicular to the long axis\") emerges in every run: 10/10 (Sec. "
      "3.1)",
      fmt::format("the seed's definition: runs whose best travels at >= {:g} deg to its initial long axis; share of "
                  "the runs >= 90 % reproduced, >= 50 % partly",
                  kSidewindingHeading)));
  {
    Verdict v = verdict("3.1 sidewinding", "the same claim, by our stricter class \"sideways wave\"", Test::Ours);
    v.rule = fmt::format(
        "ours: a sideways wave sidewinds by the seed's definition, is not commanded in unison (joint spread >= "
        "{} rad) and keeps >= 50 % of its fitness at the fine step; share of the runs >= 90 % reproduced, >= 50 % "
        "partly",
        kUnisonSpread);
    if (side_done) {
      int count = 0;
      for (std::size_t i = 0; i < sidewinding->size(); ++i) {
        const double best = sidewinding->number(i, "best_fitness").value_or(0);
        count += sideways(i) && sidewinding->number(i, "joint_spread_rad").value_or(0) >= kUnisonSpread &&
                 sidewinding->number(i, "fitness_fine_step").value_or(0) >= 0.5 * best;
      }
      grade_count(v, count, static_cast<int>(sidewinding->size()), 0.9, 0.5);
    }
    out.push_back(v);
  }
  {
    Verdict v = verdict("3.1 sidewinding",
                        "\"the shape of Snakebot takes the form of a rolling helix\" (Sec. 3.1, Fig. 4)", Test::Seed);
    v.rule =
        "measured from each sidewinding best's recording (docs/EXPERIMENTS.md \"Gait shape\"): share of the runs "
        "that sidewind whose body is a helix (one-signed bend whose plane turns >= a quarter turn along the "
        "body) >= 90 % reproduced, >= 50 % partly";
    if (side_done && !sidewinding->has("body_shape")) {
      v.outcome = Outcome::NotMeasured, v.ours = "not measured (a summary without gait shapes)";
    } else if (side_done) {
      int count = 0, sideways_runs = 0;
      for (std::size_t i = 0; i < sidewinding->size(); ++i)
        if (sideways(i)) ++sideways_runs, count += sidewinding->text(i, "body_shape") == "helix";
      if (sideways_runs > 0)
        grade_count(v, count, sideways_runs, 0.9, 0.5);
      else
        v.outcome = Outcome::NotMeasured, v.ours = "no run sidewinds";
    }
    out.push_back(v);
  }
  {
    Verdict v = verdict("3.1 sidewinding",
                        "the central segment moves on a \"circle-like\" loop around the centre of mass: a "
                        "rolling helix (Fig. 4a)",
                        Test::Ours);
    v.rule =
        "mean over the runs' best of the loop's height / length in the plane of travel (second half of the "
        "trial): >= 0.6 reproduced, >= 0.3 partly (a circle is 1)";
    if (side_done && sidewinding->has("cs_loop_ratio")) {
      const std::vector<double> ratios = numbers(*sidewinding, "cs_loop_ratio");
      v.ours = fixed(mean_of(ratios), 2);
      grade_sample(v, ratios, mean_of, [](double r) { return grade_at_least(r, 0.6, 0.3); });
    }
    out.push_back(v);
  }
}

void forward_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  const std::vector<double> side_best = best_fitness(tables.table("sidewinding", "runs"));
  const std::vector<double> forward_best = best_fitness(tables.table("forward", "runs"));
  {
    Verdict v = verdict("3.1 forward", paper::kForward, Test::Ours);
    v.rule = "mean best fitness of forward / of sidewinding: <= 0.5 reproduced, < 1 partly";
    if (!side_best.empty() && !forward_best.empty() && mean_of(side_best) > 0) {
      const double ratio = mean_of(forward_best) / mean_of(side_best);
      v.ours = fmt::format("{} / {} = {}", fixed(mean_of(forward_best)), fixed(mean_of(side_best)), fixed(ratio, 2));
      v.n = static_cast<int>(forward_best.size());
      v.interval = bootstrap_interval(forward_best, side_best, ratio_of_means);
      v.outcome = grade_interval(*v.interval, [](double r) {
        return r <= 0.5 ? Outcome::Reproduced : r < 1 ? Outcome::Partly : Outcome::Not;
      });
    }
    out.push_back(v);
  }
}

void tunnel_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  const std::vector<double> side_best = best_fitness(tables.table("sidewinding", "runs"));
  const std::vector<double> forward_best = best_fitness(tables.table("forward", "runs"));
  const auto tunnel = tables.table("tunnel", "runs");
  {
    Verdict v = verdict("3.1 tunnel", paper::kTunnelVsSidewinding, Test::Ours);
    v.rule =
        "mean best fitness: tunnel / forward > 1 (superior) and tunnel / sidewinding >= 0.5 (comparable), each "
        "decided only where its 95 % interval lies on one side: both hold reproduced, one holds partly, neither "
        "not; either undecided: inconclusive (the interval is of tunnel / forward)";
    if (tunnel && tunnel->size() > 0 && !side_best.empty() && !forward_best.empty()) {
      const std::vector<double> t = numbers(*tunnel, "best_fitness");
      const Interval vs_forward = bootstrap_interval(t, forward_best, ratio_of_means);
      const Interval vs_side = bootstrap_interval(t, side_best, ratio_of_means);
      const auto side_of = [](const Interval& i, double at) { return i.low > at ? 1 : i.high < at ? -1 : 0; };
      const int superior = side_of(vs_forward, 1), comparable = vs_side.low >= 0.5 ? 1 : vs_side.high < 0.5 ? -1 : 0;
      v.ours = fmt::format(
          "tunnel {}, forward {}, sidewinding {}; tunnel / forward {} ({} .. {}), / sidewinding {} "
          "({} .. {})",
          fixed(mean_of(t)), fixed(mean_of(forward_best)), fixed(mean_of(side_best)),
          fixed(mean_of(t) / mean_of(forward_best), 2), fixed(vs_forward.low, 2), fixed(vs_forward.high, 2),
          fixed(mean_of(t) / mean_of(side_best), 2), fixed(vs_side.low, 2), fixed(vs_side.high, 2));
      v.n = static_cast<int>(t.size());
      v.interval = vs_forward;
      v.outcome = superior == 0 || comparable == 0 ? Outcome::Inconclusive
                  : superior > 0 && comparable > 0 ? Outcome::Reproduced
                  : superior > 0 || comparable > 0 ? Outcome::Partly
                                                   : Outcome::Not;
    }
    out.push_back(v);
  }
  {
    Verdict v = verdict("3.1 tunnel", paper::kTunnelAfter, Test::Ours);
    v.rule =
        "among the runs whose best leaves the tunnel through its end (not over a wall), mean velocity after / "
        "inside: <= 0.5 reproduced, < 1 partly; no run leaving it so: not measured";
    if (tunnel && tunnel->size() > 0 && tunnel->has("tunnel_inside_velocity")) {
      std::vector<TunnelVelocities> runs;
      std::vector<double> drops;  // each leaving run's own after / inside, for the interval
      for (std::size_t i = 0; i < tunnel->size(); ++i) {
        // The task gives a velocity after the tunnel only to a body that left through its end (tasks/tunnel.h).
        const auto a = tunnel->has("tunnel_after_velocity") ? tunnel->number(i, "tunnel_after_velocity") : std::nullopt;
        const double inside = tunnel->number(i, "tunnel_inside_velocity").value_or(0);
        runs.push_back({inside, a});
        if (a && inside > 0) drops.push_back(*a / inside);
      }
      const std::optional<double> drop = tunnel_drop(runs);
      if (!drop) {
        v.ours = fmt::format("no run's best left the tunnel through its end ({} runs)", tunnel->size());
        v.outcome = Outcome::NotMeasured;
      } else {
        v.ours = fmt::format("{} of {} left through its end; after / inside = {}", drops.size(), tunnel->size(),
                             fixed(*drop, 2));
        grade_sample(v, drops, mean_of, [](double r) {
          return r <= 0.5 ? Outcome::Reproduced : r < 1 ? Outcome::Partly : Outcome::Not;
        });
      }
    }
    out.push_back(v);
  }
}

void head_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  const auto head = tables.table("head", "runs");
  {
    Verdict v = verdict("3.1 head", paper::kHeadDiameters, Test::Ours);
    v.rule = "the best run's head elevation (diameters, final 20 % of the trial): >= 2.7 reproduced, >= 1.5 partly";
    if (head && head->size() > 0 && head->has("head_elevation_diameters")) {
      const std::vector<double> elevations = numbers(*head, "head_elevation_diameters");
      v.ours = fmt::format("{} diameters", fixed(max_of(elevations)));
      grade_sample(v, elevations, max_of, [](double d) { return grade_at_least(d, 2.7, 1.5); });
    }
    out.push_back(v);
  }
}

void robustness_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  const auto sidewinding = tables.table("sidewinding", "runs");
  const bool side_done = sidewinding && sidewinding->size() > 0;
  const auto robustness = tables.table("robustness", "robustness");
  const auto robustness_row = [&](Test test, const std::string& claim, const std::string& who,
                                  const std::function<bool(const std::string&)>& include) {
    Verdict v = verdict("3.2 robustness", claim, test);
    v.rule = fmt::format(
        "{}: velocity kept, mean over the gaits of the four worlds' mean: >= 60 % reproduced, >= 30 % partly", who);
    v.decimals = 1;
    if (robustness && robustness->size() > 0) {
      const std::vector<double> kept =
          numbers(*robustness, "mean_pct", [&](std::size_t i) { return include(robustness->text(i, "gait")); });
      if (kept.empty()) {
        v.ours = "no such gait", v.outcome = Outcome::NotMeasured;
      } else {
        v.ours = fmt::format("{} %", fixed(mean_of(kept), 1));
        grade_sample(v, kept, mean_of, [](double k) { return grade_at_least(k, 60, 30); });
      }
    }
    out.push_back(v);
  };
  robustness_row(Test::Seed, paper::kRobustness, "the seed's sample: every best-of-run gait of sidewinding",
                 [](const std::string&) { return true; });
  robustness_row(Test::Ours, "the same, over the gaits that sidewind", "ours: the best-of-run gaits that sidewind",
                 [&](const std::string& gait) {
                   if (!side_done) return false;
                   for (std::size_t i = 0; i < sidewinding->size(); ++i)
                     if (sidewinding->text(i, "run") == "runs/" + gait) return sideways(*sidewinding, i);
                   return false;
                 });
}

namespace {

// The rows of an adaptation section `name`, headed `heading`: recovery by velocity (the seed's measure)
// and by our fitness, per damage level, graded against the seed's Fig. 12a.
void adaptation_rows(const SectionTables& tables, const std::string& name, const std::string& heading,
                     std::vector<Verdict>& out) {
  const auto adaptation = tables.table(name, "adaptation");
  for (std::size_t level = 0; level < std::size(paper::kDamageLevels); ++level) {
    const int k = paper::kDamageLevels[level];
    const double seed = paper::kRecoveryPct[level];
    const auto grade = [seed](double r) { return grade_at_least(r, seed - 10, seed / 2); };
    for (const Test test : {Test::Seed, Test::Ours}) {
      const bool by_velocity = test == Test::Seed;
      Verdict v =
          verdict(heading,
                  by_velocity ? fmt::format("recovery with {} damaged: {} (Fig. 12a)", k, paper::kRecovery[level])
                              : fmt::format("the same, by our fitness ({} damaged)", k),
                  test);
      v.rule = fmt::format(
          "{}: mean final recovery (each run's best / the fittest healthy gait): >= {:g} % reproduced, >= {:g} % "
          "partly",
          by_velocity ? "the seed's measure, the whole trial's velocity" : "ours, the guarded fitness", seed - 10,
          seed / 2);
      v.decimals = 1;
      if (adaptation) {
        for (std::size_t i = 0; i < adaptation->size(); ++i) {
          if (adaptation->text(i, "damaged_joints") != fmt::format("{}", k)) continue;
          const std::string mean_column = by_velocity ? "velocity_recovery_final_pct" : "recovery_final_pct";
          const std::string runs_column = by_velocity ? "velocity_recovery_runs" : "recovery_runs";
          if (!adaptation->has(mean_column)) {
            v.outcome = Outcome::NotMeasured, v.ours = "not measured (a summary without this column)";
            continue;
          }
          const std::optional<double> mean = adaptation->number(i, mean_column);
          if (!mean) continue;
          v.ours = fmt::format("{} %", fixed(*mean, 1));
          if (adaptation->has(runs_column)) {
            grade_sample(v, number_list(adaptation->text(i, runs_column)), mean_of, grade);
          } else {
            v.outcome = grade(*mean);  // a summary from before the per-run columns: the mean alone
          }
          if (k == 1 && !by_velocity && adaptation->has("generation_reaching_100")) {
            const std::string reached = adaptation->text(i, "generation_reaching_100");
            v.ours += fmt::format("; the mean reaches 100 %: {}",
                                  reached == "not reached" ? reached : "generation " + reached);
          }
        }
      }
      out.push_back(v);
    }
  }
}

}  // namespace

void adaptation_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  adaptation_rows(tables, "adaptation", "3.3 adaptation", out);
}

void adaptation_limp_hops_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  adaptation_rows(tables, "adaptation_limp_hops", "3.3 adaptation, limp hops no launch", out);
}

void seed_literal_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  out.push_back(sidewinding_count(
      tables.table("seed_literal", "runs"),
      "the same claim, evolved under the seed's own setup (plain fitness, no launch rule)",
      fmt::format("the seed's definition (heading >= {:g} deg) over the runs of the seed's own fitness; share of the "
                  "runs >= 90 % reproduced, >= 50 % partly",
                  kSidewindingHeading)));
}

void rolling_resistance_verdicts(const SectionTables& tables, std::vector<Verdict>& out) {
  out.push_back(sidewinding_count(
      tables.table("rolling_resistance", "runs"), "the same claim, evolved with rolling resistance (ours, c = 0.015)",
      fmt::format("the seed's definition (heading >= {:g} deg) over the runs evolved with rolling resistance on every "
                  "contact; share of the runs >= 90 % reproduced, >= 50 % partly",
                  kSidewindingHeading)));
}

namespace {

std::string tally(const std::vector<Verdict>& verdicts, Test test) {
  std::map<Outcome, int> counts;
  int rows = 0;
  for (const Verdict& v : verdicts)
    if (v.test == test) ++counts[v.outcome], ++rows;
  std::vector<std::string> parts;
  for (const Outcome o : {Outcome::Reproduced, Outcome::Partly, Outcome::Inconclusive, Outcome::Not,
                          Outcome::NotMeasured, Outcome::NotRun})
    if (counts[o] > 0) parts.push_back(fmt::format("{} {}", counts[o], outcome_name(o)));
  return fmt::format("{} rows: {}", rows, fmt::join(parts, ", "));
}

// The figure of the first row of `section` whose claim starts with `claim_start` and is of `test`.
std::string figure_of(const std::vector<Verdict>& verdicts, const std::string& section, Test test,
                      const std::string& claim_start = "") {
  for (const Verdict& v : verdicts)
    if (v.section == section && v.test == test && v.claim.starts_with(claim_start))
      return v.ours.empty() ? "not run yet" : v.ours;
  return "not run yet";
}

}  // namespace

Figure verdict_figure(const Verdict& v) {
  return {fmt::format("{} ({})", v.section, v.test == Test::Seed ? "the seed's test" : "our test"),
          v.ours.empty() ? "n/a" : v.ours, v.claim,
          fmt::format("{}; n = {}, 95 % interval {} ({})", outcome_name(v.outcome), v.n,
                      v.interval ? v.interval_text() : "none", v.rule)};
}

std::vector<std::string> paper_answer(const std::vector<Verdict>& verdicts) {
  // Recovery by the seed's measure per damage level, in one adaptation section; "not run yet" if it is not.
  const auto recovery_of = [&](const std::string& section) -> std::string {
    std::vector<std::string> recovery;
    bool any = false;
    for (const Verdict& v : verdicts)
      if (v.section == section && v.test == Test::Seed) {
        recovery.push_back(v.ours.empty() ? "?" : v.ours);
        any = any || !v.ours.empty();
      }
    return any ? fmt::format("{}", fmt::join(recovery, " / ")) : "not run yet";
  };
  return {
      fmt::format("By the seed's own tests ({}); by ours ({}).", tally(verdicts, Test::Seed),
                  tally(verdicts, Test::Ours)),
      fmt::format("Runs that sidewind by the seed's definition (heading): {}; that are a sideways wave, our "
                  "stricter class: {}; with rolling resistance (ours): {}.",
                  figure_of(verdicts, "3.1 sidewinding", Test::Seed, "sidewinding"),
                  figure_of(verdicts, "3.1 sidewinding", Test::Ours, "the same"),
                  figure_of(verdicts, "3.1 sidewinding", Test::Seed, "the same claim, evolved with rolling")),
      fmt::format("The seed's \"rolling helix\", measured from the recordings: {} of the sidewinding bests are "
                  "helices.",
                  figure_of(verdicts, "3.1 sidewinding", Test::Seed, "\"the shape")),
      fmt::format("Velocity kept among obstacles: {} over every best-of-run gait, {} over the sidewinding ones "
                  "(the seed: 60-80 %).",
                  figure_of(verdicts, "3.2 robustness", Test::Seed), figure_of(verdicts, "3.2 robustness", Test::Ours)),
      fmt::format("Recovery from {} damaged segments by the seed's measure: {} (the seed: {} %); with a limp "
                  "joint's hops not a launch: {}.",
                  fmt::join(paper::kDamageLevels, " / "), recovery_of("3.3 adaptation"),
                  fmt::join(paper::kRecoveryPct, " / "), recovery_of("3.3 adaptation, limp hops no launch")),
  };
}

}  // namespace snakebot::experiment
