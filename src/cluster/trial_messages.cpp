#include "cluster/trial_messages.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "gp/genome_xml.h"
#include "gp/score_json.h"

namespace snakebot::cluster {
namespace {

// The next line of `text` from `at` (without its '\n'); `at` moves past it.
std::string_view next_line(const std::string& text, std::size_t& at) {
  const std::size_t end = text.find('\n', at);
  if (end == std::string::npos) throw std::invalid_argument("trial message: truncated");
  const std::string_view line(text.data() + at, end - at);
  at = end + 1;
  return line;
}

std::uint64_t parse_id(std::string_view line) {
  if (line.empty() || line.find_first_not_of("0123456789") != std::string_view::npos)
    throw std::invalid_argument("trial message: bad id");
  return std::stoull(std::string(line));
}

gp::Score parse_score(std::string_view line) {
  return gp::score_from_json(nlohmann::ordered_json::parse(line.begin(), line.end()));
}

}  // namespace

std::string job_text(std::uint64_t id, const gp::TrialJob& job, const std::string& genome_xml) {
  std::string text = std::to_string(id) + "\n";
  if (job.first)
    text += "confirm\n" + gp::to_json(*job.first).dump() + "\n";
  else
    text += job.confirm_if_pending ? "first+confirm\n" : "first\n";
  return text + genome_xml;
}

ReceivedJob parse_job(const std::string& text) {
  ReceivedJob r;
  std::size_t at = 0;
  r.id = parse_id(next_line(text, at));
  const std::string_view mode = next_line(text, at);
  if (mode == "confirm") {
    r.first = parse_score(next_line(text, at));
    r.has_first = true;
  } else if (mode == "first+confirm") {
    r.confirm_if_pending = true;
  } else if (mode != "first") {
    throw std::invalid_argument("trial message: bad mode");
  }
  r.genome = gp::parse_genome_xml(text.substr(at), "trial job");
  return r;
}

std::string outcome_text(std::uint64_t id, const gp::TrialOutcome& outcome, const JobTimes& times) {
  return fmt::format("{}\n{}\n{} {}\n{}", id, outcome.confirmed ? 1 : 0, times.run, times.on_rank,
                     gp::to_json(outcome.score).dump());
}

ReceivedOutcome parse_outcome(const std::string& text) {
  ReceivedOutcome r;
  std::size_t at = 0;
  r.id = parse_id(next_line(text, at));
  const std::string_view confirmed = next_line(text, at);
  if (confirmed != "0" && confirmed != "1") throw std::invalid_argument("trial message: bad confirmed flag");
  r.outcome.confirmed = confirmed == "1";
  const std::string times(next_line(text, at));
  std::size_t run_end = 0, on_rank_end = 0;
  r.times.run = std::stod(times, &run_end);  // std::invalid_argument when not a number
  if (run_end >= times.size() || times[run_end] != ' ') throw std::invalid_argument("trial message: bad times");
  const std::string on_rank = times.substr(run_end + 1);
  r.times.on_rank = std::stod(on_rank, &on_rank_end);
  if (on_rank_end != on_rank.size()) throw std::invalid_argument("trial message: bad times");
  r.outcome.score = parse_score(std::string_view(text).substr(at));
  return r;
}

}  // namespace snakebot::cluster
