#pragma once
// For each claim of the seed's Section 3, a plain verdict — reproduced, partly, or not — computed from an
// `experiment paper` directory (each section's summary.json, written from its runs' files). The rules are
// ours (the seed states its claims in words or single numbers); each verdict carries its rule, and
// docs/RESULTS.md lists them.
#include <optional>
#include <string>
#include <vector>

namespace snakebot::experiment {

enum class Outcome { Reproduced, Partly, Not, NotRun };
const char* outcome_name(Outcome o);  // "reproduced", "partly", "not reproduced", "not run yet"

struct Verdict {
  std::string section;  // the paper's section: "3.1 sidewinding"
  std::string claim;    // what the seed says
  std::string ours;     // our figure, as measured
  std::string rule;     // how ours is graded (our rule)
  Outcome outcome = Outcome::NotRun;
};

// A value graded against two thresholds: >= reproduced_at is Reproduced, >= partly_at Partly, else Not.
Outcome grade_at_least(double value, double reproduced_at, double partly_at);
// A value that should be small: <= reproduced_at Reproduced, <= partly_at Partly, else Not.
Outcome grade_at_most(double value, double reproduced_at, double partly_at);

// The drop of the seed's Fig. 6c: over the runs whose best left the tunnel through its end (those with a
// velocity after it; tasks/tunnel.h), their mean velocity after over their mean velocity inside. nullopt if
// none left (or none moved inside). The tunnel section's summary and the paper's verdict both use it.
struct TunnelVelocities {
  double inside = 0;
  std::optional<double> after;  // absent: the run's best did not leave through the end
};
std::optional<double> tunnel_drop(const std::vector<TunnelVelocities>& runs);

// The sections of `experiment paper`, in the order it runs them; each is DIR/NAME.
const std::vector<std::string>& paper_sections();

// Every claim's verdict for the paper directory `dir`; a claim whose sections are not finished (no
// summary.json) is NotRun. Throws snakebot::UserError for a summary.json that is not one.
std::vector<Verdict> paper_verdicts(const std::string& dir);

}  // namespace snakebot::experiment
