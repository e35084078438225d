#pragma once
// The texts the trial farm (cluster/trial_farm.h) sends between rank 0 and the ranks that run its trials:
// a job (a genome and what to run on it) and its outcome. Plain text, so that this is testable in one
// process and a message can be read in a log: the genome as its XML (gp/genome_xml.h, exact constants), a
// score as its JSON (gp/score_json.h, doubles written to round-trip exactly), so that a trial run on
// another rank gives the engine the very doubles a local one would.
#include <cstdint>
#include <string>

#include "gp/trial_job.h"

namespace snakebot::cluster {

// "ID\nMODE\n[first score JSON\n]GENOME XML": MODE is "first", "first+confirm" (confirm if pending) or
// "confirm" (then the first trial's score follows).
std::string job_text(std::uint64_t id, const gp::TrialJob& job, const std::string& genome_xml);

// A job as it arrives; `job()` points into it, so it must outlive the job's run.
struct ReceivedJob {
  std::uint64_t id = 0;
  gp::Genome genome;
  gp::Score first;
  bool has_first = false;
  bool confirm_if_pending = false;
  gp::TrialJob job() const { return {&genome, has_first ? &first : nullptr, confirm_if_pending}; }
};
// Throws std::invalid_argument (or snakebot::UserError from the genome parser) for a text job_text did not write.
ReceivedJob parse_job(const std::string& text);

// How long a job took on the rank that ran it, for the farm's account of its own overhead
// (cluster/farm_account.h), never for the results: `run`, its trial(s) on a slot; `on_rank`, from its
// arrival to its outcome leaving (the run, and any wait for a free slot).
struct JobTimes {
  double run = 0;
  double on_rank = 0;
};

// "ID\nCONFIRMED(0|1)\nRUN ON_RANK\nSCORE JSON".
std::string outcome_text(std::uint64_t id, const gp::TrialOutcome& outcome, const JobTimes& times);
struct ReceivedOutcome {
  std::uint64_t id = 0;
  gp::TrialOutcome outcome;
  JobTimes times;
};
ReceivedOutcome parse_outcome(const std::string& text);

}  // namespace snakebot::cluster
