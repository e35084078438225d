#include "experiment/verdicts.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/parse_number.h"
#include "experiment/paper_figures.h"
#include "experiment/runs.h"
#include "experiment/summary.h"

namespace snakebot::experiment {
namespace {

// One table of a section's summary.json, its cells by column name.
class SummaryTable {
 public:
  SummaryTable(const nlohmann::json& table, std::string where) : where_(std::move(where)) {
    const auto& columns = table.at("columns");
    for (std::size_t i = 0; i < columns.size(); ++i) index_[columns[i].get<std::string>()] = i;
    for (const auto& row : table.at("rows")) rows_.push_back(row.get<std::vector<std::string>>());
  }
  std::size_t size() const { return rows_.size(); }
  bool has(const std::string& column) const { return index_.count(column) > 0; }
  const std::string& text(std::size_t row, const std::string& column) const {
    const auto it = index_.find(column);
    if (it == index_.end()) throw UserError(fmt::format("{}: no column {}", where_, column));
    return rows_.at(row).at(it->second);
  }
  // The cell as a number; nullopt for an empty cell or "n/a" (a figure the run does not have).
  std::optional<double> number(std::size_t row, const std::string& column) const {
    const std::string& t = text(row, column);
    if (t.empty() || t == "n/a") return std::nullopt;
    const std::optional<double> value = parse_double(t);
    if (!value) throw UserError(fmt::format("{}: row {}, column {}: not a number: {}", where_, row + 1, column, t));
    return value;
  }

 private:
  std::string where_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> rows_;
};

// DIR/NAME/summary.json's table, or nullopt when the section has not finished (no summary.json).
std::optional<SummaryTable> section_table(const std::string& dir, const std::string& section,
                                          const std::string& table) {
  const std::string path = fmt::format("{}/{}/summary.json", dir, section);
  const std::optional<std::string> text = try_read_file(path);
  if (!text) return std::nullopt;
  try {
    return SummaryTable(nlohmann::json::parse(*text).at("tables").at(table), path);
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: not a summary with a table {}: {}", path, table, e.what()));
  }
}

double mean_of(const SummaryTable& t, const std::string& column) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (auto v = t.number(i, column)) sum += *v, ++n;
  return n > 0 ? sum / n : 0;
}

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Reproduced: return "reproduced";
    case Outcome::Partly: return "partly";
    case Outcome::Not: return "not reproduced";
    case Outcome::NotRun: return "not run yet";
  }
  return "?";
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

const std::vector<std::string>& paper_sections() {
  static const std::vector<std::string> sections = {"sidewinding", "robustness", "adaptation", "forward",
                                                    "tunnel",      "head",       "serpenoid"};
  return sections;
}

std::vector<Verdict> paper_verdicts(const std::string& dir) {
  std::vector<Verdict> out;
  const auto sidewinding = section_table(dir, "sidewinding", "runs");
  const auto forward = section_table(dir, "forward", "runs");
  const auto tunnel = section_table(dir, "tunnel", "runs");
  const auto head = section_table(dir, "head", "runs");
  const auto robustness = section_table(dir, "robustness", "robustness");
  const auto adaptation = section_table(dir, "adaptation", "adaptation");

  {
    Verdict v{"3.1 sidewinding", "sidewinding emerges in every run: 10/10 (Sec. 3.1)", "", "", Outcome::NotRun};
    v.rule = fmt::format(
        "runs whose best sidewinds (heading >= 60 deg), is not a rolling arc (joint spread >= {} rad) "
        "and keeps >= 50 % of its fitness at the fine step: >= 90 % of the runs reproduced, >= 50 % partly",
        kUnisonSpread);
    if (sidewinding && sidewinding->size() > 0) {
      int count = 0;
      for (std::size_t i = 0; i < sidewinding->size(); ++i) {
        const double best = sidewinding->number(i, "best_fitness").value_or(0);
        count += sidewinding->text(i, "sidewinding") == "yes" &&
                 sidewinding->number(i, "joint_spread_rad").value_or(0) >= kUnisonSpread &&
                 sidewinding->number(i, "fitness_fine_step").value_or(0) >= 0.5 * best;
      }
      const auto runs = static_cast<int>(sidewinding->size());
      v.ours = fmt::format("{}/{}", count, runs);
      v.outcome = grade_at_least(static_cast<double>(count) / runs, 0.9, 0.5);
    }
    out.push_back(v);
  }
  {
    Verdict v{"3.1 sidewinding",
              "the central segment moves on a \"circle-like\" loop around the centre of mass: a "
              "rolling helix (Fig. 4a)",
              "", "", Outcome::NotRun};
    v.rule =
        "mean over the runs' best of the loop's height / length in the plane of travel (second half of the "
        "trial): >= 0.6 reproduced, >= 0.3 partly (a circle is 1)";
    if (sidewinding && sidewinding->size() > 0 && sidewinding->has("cs_loop_ratio")) {
      const double ratio = mean_of(*sidewinding, "cs_loop_ratio");
      v.ours = fixed(ratio, 2);
      v.outcome = grade_at_least(ratio, 0.6, 0.3);
    }
    out.push_back(v);
  }
  // Mean best fitness of a finished section; -1 when it is not finished.
  const double side_mean = sidewinding && sidewinding->size() > 0 ? mean_of(*sidewinding, "best_fitness") : -1;
  const double forward_mean = forward && forward->size() > 0 ? mean_of(*forward, "best_fitness") : -1;
  {
    Verdict v{"3.1 forward", paper::kForward, "", "", Outcome::NotRun};
    v.rule = "mean best fitness of forward / of sidewinding: <= 0.5 reproduced, < 1 partly";
    if (side_mean > 0 && forward_mean >= 0) {
      const double ratio = forward_mean / side_mean;
      v.ours = fmt::format("{} / {} = {}", fixed(forward_mean), fixed(side_mean), fixed(ratio, 2));
      v.outcome = ratio <= 0.5 ? Outcome::Reproduced : ratio < 1 ? Outcome::Partly : Outcome::Not;
    }
    out.push_back(v);
  }
  {
    Verdict v{"3.1 tunnel", paper::kTunnelVsSidewinding, "", "", Outcome::NotRun};
    v.rule = "mean best fitness: tunnel > forward, and tunnel / sidewinding >= 0.5: both reproduced, one partly";
    if (tunnel && tunnel->size() > 0 && side_mean > 0 && forward_mean >= 0) {
      const double t = mean_of(*tunnel, "best_fitness");
      const bool superior = t > forward_mean, comparable = t / side_mean >= 0.5;
      v.ours = fmt::format("tunnel {}, forward {}, sidewinding {}", fixed(t), fixed(forward_mean), fixed(side_mean));
      v.outcome = superior && comparable   ? Outcome::Reproduced
                  : superior || comparable ? Outcome::Partly
                                           : Outcome::Not;
    }
    out.push_back(v);
  }
  {
    Verdict v{"3.1 tunnel", paper::kTunnelAfter, "", "", Outcome::NotRun};
    v.rule =
        "among the runs whose best leaves the tunnel through its end (not over a wall), mean velocity after / "
        "inside: <= 0.5 reproduced, < 1 partly; no run leaving it so: not reproduced";
    if (tunnel && tunnel->size() > 0 && tunnel->has("tunnel_inside_velocity")) {
      std::vector<TunnelVelocities> runs;
      int left = 0;
      for (std::size_t i = 0; i < tunnel->size(); ++i) {
        // The task gives a velocity after the tunnel only to a body that left through its end (tasks/tunnel.h).
        const auto a = tunnel->has("tunnel_after_velocity") ? tunnel->number(i, "tunnel_after_velocity") : std::nullopt;
        runs.push_back({tunnel->number(i, "tunnel_inside_velocity").value_or(0), a});
        left += a.has_value();
      }
      const std::optional<double> drop = tunnel_drop(runs);
      if (!drop) {
        v.ours = fmt::format("no run's best left the tunnel through its end ({} runs)", tunnel->size());
        v.outcome = Outcome::Not;
      } else {
        const double ratio = *drop;
        v.ours =
            fmt::format("{} of {} left through its end; after / inside = {}", left, tunnel->size(), fixed(ratio, 2));
        v.outcome = ratio <= 0.5 ? Outcome::Reproduced : ratio < 1 ? Outcome::Partly : Outcome::Not;
      }
    }
    out.push_back(v);
  }
  {
    Verdict v{"3.1 head", paper::kHeadDiameters, "", "", Outcome::NotRun};
    v.rule = "the best run's head elevation (diameters, final 20 % of the trial): >= 2.7 reproduced, >= 1.5 partly";
    if (head && head->size() > 0 && head->has("head_elevation_diameters")) {
      double best = 0;
      for (std::size_t i = 0; i < head->size(); ++i)
        best = std::max(best, head->number(i, "head_elevation_diameters").value_or(0));
      v.ours = fmt::format("{} diameters", fixed(best));
      v.outcome = grade_at_least(best, 2.7, 1.5);
    }
    out.push_back(v);
  }
  {
    Verdict v{"3.2 robustness", paper::kRobustness, "", "", Outcome::NotRun};
    v.rule = "velocity kept, mean over the gaits of the four worlds' mean: >= 60 % reproduced, >= 30 % partly";
    if (robustness && robustness->size() > 0) {
      const double kept = mean_of(*robustness, "mean_pct");
      v.ours = fmt::format("{} %", fixed(kept, 1));
      v.outcome = grade_at_least(kept, 60, 30);
    }
    out.push_back(v);
  }
  const double seed_recovery[] = {100, 94, 77, 64};
  for (std::size_t level = 0; level < std::size(paper::kDamageLevels); ++level) {
    const int k = paper::kDamageLevels[level];
    Verdict v{"3.3 adaptation", fmt::format("recovery with {} damaged: {} (Fig. 12a)", k, paper::kRecovery[level]), "",
              "", Outcome::NotRun};
    v.rule = fmt::format(
        "mean final recovery of the velocity (the seed's measure: each run's best / the fittest healthy "
        "gait; by fitness where a summary has no velocity column): >= {} % reproduced, >= {} % partly",
        seed_recovery[level] - 10, seed_recovery[level] / 2);
    if (adaptation) {
      for (std::size_t i = 0; i < adaptation->size(); ++i) {
        if (adaptation->text(i, "damaged_joints") != fmt::format("{}", k)) continue;
        const double by_fitness = adaptation->number(i, "recovery_final_pct").value_or(0);
        const std::optional<double> by_velocity = adaptation->has("velocity_recovery_final_pct")
                                                      ? adaptation->number(i, "velocity_recovery_final_pct")
                                                      : std::nullopt;
        const double r = by_velocity.value_or(by_fitness);
        v.ours = by_velocity ? fmt::format("{} % (by fitness {} %)", fixed(r, 1), fixed(by_fitness, 1))
                             : fmt::format("{} %", fixed(r, 1));
        v.outcome = grade_at_least(r, seed_recovery[level] - 10, seed_recovery[level] / 2);
        if (k == 1) {
          const std::string reached = adaptation->text(i, "generation_reaching_100");
          v.ours +=
              fmt::format("; the mean reaches 100 %: {}", reached == "not reached" ? reached : "generation " + reached);
        }
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace snakebot::experiment
