#pragma once
// The statistics of transfer (ours, issue 15; the experiment is experiment/transfer.cpp): what a gait keeps
// of its fitness in the other engine, how its heading changes, and whether it is still the same kind of
// gait. Functions of the two trials' scores alone.
#include <optional>
#include <string>
#include <vector>

#include "gp/score.h"
#include "sim/trial.h"

namespace snakebot::experiment {

// A gait whose home fitness is below this (1 % of the task's target of 100) barely moves: what it keeps
// elsewhere is a ratio of noise, so it is listed but left out of the figures.
inline constexpr double kMovingFitness = 1.0;

// A trial's kind, as the summaries of the evolving experiments classify a best gait (experiment/runs.h):
// "invalid: RULE" (its first flag, "?" without one), "not sideways" (heading below kSidewindingHeading),
// "rolling arc" (joints in unison: spread below kUnisonSpread) or "sidewinding".
std::string gait_kind(const sim::TrialResult& trial, double joint_spread_rad);

// The change of heading from `home_deg` to `other_deg`, the shorter way round: in [-180, 180) (a trial's
// heading is in [0, 90], sim/trial.h, so in practice in [-90, 90]).
double heading_change_deg(double home_deg, double other_deg);

// One gait in its home engine and in the other.
struct Transfer {
  std::string home_kind, other_kind;
  bool moves = false;                        // valid at home with fitness >= kMovingFitness: in the figures
  std::optional<double> kept_pct;            // 100 * other / home fitness, when it moves
  std::optional<double> heading_change_deg;  // when it moves and is valid in the other engine
};
Transfer transfer_of(const gp::Score& home, const gp::Score& other, double joint_spread_rad);

// The figures over the gaits that move at home.
struct TransferTotals {
  int scored = 0;                      // gaits that move at home
  std::vector<double> kept_pct;        // one per gait scored
  std::vector<double> heading_change;  // absolute, deg: one per gait scored that is valid in the other engine
  int same_kind = 0;                   // of those scored, the same kind in both engines
  int home_sidewinders = 0;            // of those scored, sidewinding at home
  int still_sidewinding = 0;           // of those, sidewinding in the other engine too
  void add(const Transfer& t);
};

}  // namespace snakebot::experiment
