#pragma once
// For each claim of the seed's Section 3, a plain verdict computed from an `experiment paper` directory (each
// section's summary.json, written from its runs' files). The thresholds are ours (the seed states its claims
// in words or single numbers); each verdict carries its rule, its n and the 95 % interval of its figure, and
// where our test of a claim differs from the seed's own, both get a row (docs/EXPERIMENTS.md "Verdicts").
// The one grading rule: both ends of the interval are graded by the claim's thresholds; if they agree that is
// the verdict, otherwise it is "inconclusive" (the figure's uncertainty spans two grades).
#include <optional>
#include <string>
#include <vector>

#include "core/statistics.h"
#include "experiment/summary.h"

namespace snakebot::experiment {

enum class Outcome { Reproduced, Partly, Not, Inconclusive, NotMeasured, NotRun };
// "reproduced", "partly", "not reproduced", "inconclusive", "not measured", "not run yet"
const char* outcome_name(Outcome o);

// Whose test a verdict row applies: the seed's own words taken literally, or ours (stricter or quantified).
enum class Test { Seed, Ours };
const char* test_name(Test t);  // "the seed's", "ours"

struct Verdict {
  std::string source;   // the paper directory's section whose files it grades (experiment/sections.h): "tunnel"
  std::string section;  // the paper's section: "3.1 sidewinding"
  std::string claim;    // what the seed says
  std::string ours;     // our figure, as measured
  std::string rule;     // how ours is graded (our rule)
  Outcome outcome = Outcome::NotRun;
  Test test = Test::Ours;
  int n = 0;                          // runs or gaits the figure is over
  std::optional<Interval> interval;   // 95 %: exact binomial for a count, bootstrap over runs otherwise
  int decimals = 2;                   // of the interval's ends, as the figure is written
  std::string interval_text() const;  // "0.56 .. 1.00", or "" when there is none
};

// A value graded against two thresholds: >= reproduced_at is Reproduced, >= partly_at Partly, else Not.
Outcome grade_at_least(double value, double reproduced_at, double partly_at);
// A value that should be small: <= reproduced_at Reproduced, <= partly_at Partly, else Not.
Outcome grade_at_most(double value, double reproduced_at, double partly_at);
// The one rule: `grade` of both ends of `interval`; the same grade, or Inconclusive.
template <class Grade>
Outcome grade_interval(const Interval& interval, Grade grade) {
  const Outcome low = grade(interval.low), high = grade(interval.high);
  return low == high ? low : Outcome::Inconclusive;
}

// The drop of the seed's Fig. 6c: over the runs whose best left the tunnel through its end (those with a
// velocity after it; tasks/tunnel.h), their mean velocity after over their mean velocity inside. nullopt if
// none left (or none moved inside). The tunnel section's summary and the paper's verdict both use it.
struct TunnelVelocities {
  double inside = 0;
  std::optional<double> after;  // absent: the run's best did not leave through the end
};
std::optional<double> tunnel_drop(const std::vector<TunnelVelocities>& runs);

// Each section's rows of the paper's verdicts (experiment/sections.h lists which section gives which), from the
// summaries of a paper directory: a claim whose sections are not finished (no summary.json) is NotRun.
class SectionTables;
using VerdictRule = void (*)(const SectionTables& tables, std::vector<Verdict>& out);
void sidewinding_verdicts(const SectionTables& tables, std::vector<Verdict>& out);  // 4 rows
void forward_verdicts(const SectionTables& tables, std::vector<Verdict>& out);      // 1
void tunnel_verdicts(const SectionTables& tables, std::vector<Verdict>& out);       // 2
void head_verdicts(const SectionTables& tables, std::vector<Verdict>& out);         // 1
void robustness_verdicts(const SectionTables& tables, std::vector<Verdict>& out);   // 2: the seed's sample, ours
void adaptation_verdicts(const SectionTables& tables, std::vector<Verdict>& out);   // 8: per k, the seed's, ours
// The same 8, for the adaptation section whose launch rule forgives a limp joint's hops.
void adaptation_limp_hops_verdicts(const SectionTables& tables, std::vector<Verdict>& out);
void seed_literal_verdicts(const SectionTables& tables, std::vector<Verdict>& out);        // 1
void rolling_resistance_verdicts(const SectionTables& tables, std::vector<Verdict>& out);  // 1

// A verdict as a row of the paper's summary (its one writer, experiment/paper.cpp, and the test that reads it).
Figure verdict_figure(const Verdict& v);

// The answer in five lines, from the verdicts: the tally by the seed's tests and by ours, then sidewinding,
// robustness and recovery. paper.html, the paper summary and the README's top show these very lines.
std::vector<std::string> paper_answer(const std::vector<Verdict>& verdicts);

}  // namespace snakebot::experiment
