#include "cluster/trial_farm.h"

#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "cluster/mpi_collectives.h"
#include "cluster/trial_messages.h"
#include "gp/genome_xml.h"
#include "tasks/evaluate.h"

namespace snakebot::cluster {
namespace {

// Point-to-point messages between rank 0 and each other rank, in MPI's order per pair.
enum Tag : int { kSlots = 101, kConfig, kJob, kOutcome, kStop };

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void send_text(const std::string& text, int to, Tag tag) {
  if (MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Send failed");
}

// The message `status` announced (MPI_Iprobe), received.
std::string receive_text(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  if (MPI_Recv(text.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
      MPI_SUCCESS)
    throw std::runtime_error("MPI_Recv failed");
  return text;
}

std::optional<MPI_Status> probe(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  if (MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Iprobe failed");
  if (!flag) return std::nullopt;
  return status;
}

// Sleeps idle_pause_us between polls that find nothing.
class Backoff {
 public:
  void progressed() { idle_ = 0; }
  void idle() {
    ++idle_;
    std::this_thread::sleep_for(std::chrono::microseconds(idle_pause_us(idle_)));
  }

 private:
  int idle_ = 0;
};

// SNAKEBOT_TEST_KILL_RANK=R:N: rank R dies (SIGKILL, as when its node goes down) when its N-th job
// arrives; for the test of a dead rank (tests/cluster/farm_mpi.sh).
std::optional<long> kill_after_jobs(int rank) {
  const char* v = std::getenv("SNAKEBOT_TEST_KILL_RANK");
  if (v == nullptr) return std::nullopt;
  const std::string s(v);
  const std::size_t colon = s.find(':');
  if (colon == std::string::npos || std::stoi(s.substr(0, colon)) != rank) return std::nullopt;
  return std::stol(s.substr(colon + 1));
}

}  // namespace

int idle_pause_us(int idle) { return idle < 10 ? 20 * idle : idle < 2500 ? 200 : 2000; }

TrialFarm::TrialFarm(int own_threads) : own_(own_threads) {
  const int n = world_size();
  remote_slots_.resize(static_cast<std::size_t>(n - 1));
  for (int r = 1; r < n; ++r)
    if (MPI_Recv(&remote_slots_[static_cast<std::size_t>(r - 1)], 1, MPI_INT, r, kSlots, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Recv failed");
}

TrialFarm::~TrialFarm() {
  for (int r = 1; r < ranks(); ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, kStop, MPI_COMM_WORLD);
}

int TrialFarm::slots() const {
  int s = own_.threads();
  for (int r : remote_slots_) s += r;
  return s;
}

gp::Evaluator TrialFarm::evaluator(const Config& config) {
  // Rank 0's own slots score with the configuration read back from the text the other ranks receive, as
  // they do, so that no job's result can depend on where it ran (the text holds every value exactly: a
  // resumed run reads its configuration from it too).
  std::string toml = to_toml(config);
  gp::Evaluator local = tasks::genome_evaluator(config_from_toml(toml, "the farm's configuration"));
  gp::Evaluator farmed = local;
  farmed.batch = [this, toml = std::move(toml), local](std::span<const gp::TrialJob> jobs) {
    return run(toml, local, jobs);
  };
  return farmed;
}

void TrialFarm::send_config(const std::string& config_toml) {
  if (config_toml == served_config_) return;
  for (int r = 1; r < ranks(); ++r) send_text(config_toml, r, kConfig);
  served_config_ = config_toml;
}

std::vector<gp::TrialOutcome> TrialFarm::run(const std::string& config_toml, const gp::Evaluator& local,
                                             std::span<const gp::TrialJob> jobs) {
  if (jobs.empty()) return {};
  send_config(config_toml);
  const auto batch_start = Clock::now();
  std::vector<gp::TrialOutcome> outcomes(jobs.size());
  std::vector<int> credit = remote_slots_;           // free slots of rank r at [r - 1]
  std::vector<Clock::time_point> sent(jobs.size());  // when a remote job left
  std::size_t next = 0, done = 0;
  Backoff backoff;
  while (done < jobs.size()) {
    bool progressed = false;
    // Hand out: the other ranks first (their jobs travel), then rank 0's own slots.
    for (std::size_t r = 0; r < credit.size(); ++r)
      for (; next < jobs.size() && credit[r] > 0; ++next, --credit[r], progressed = true) {
        const std::string text = job_text(next, jobs[next], gp::genome_to_xml(*jobs[next].genome));
        sent[next] = Clock::now();
        send_text(text, static_cast<int>(r + 1), kJob);
        account_.bytes_out += static_cast<std::int64_t>(text.size());
        ++account_.remote_jobs;
      }
    for (; next < jobs.size() && own_.free() > 0; ++next, progressed = true) {
      const gp::TrialJob job = jobs[next];
      own_.submit(next, [&local, job] { return gp::run_trial_job(local, job); });
    }
    // Collect.
    for (TrialSlots::Finished& f : own_.take_finished()) {
      outcomes[f.id] = std::move(f.outcome);
      account_.trial_seconds += f.seconds;
      ++done;
      progressed = true;
    }
    while (const std::optional<MPI_Status> status = probe(MPI_ANY_SOURCE, kOutcome)) {
      const std::string text = receive_text(*status);
      ReceivedOutcome r = parse_outcome(text);
      if (r.id >= jobs.size()) throw std::runtime_error("trial farm: an outcome for no job");
      account_.bytes_back += static_cast<std::int64_t>(text.size());
      account_.remote_turnaround += seconds_since(sent[r.id]);
      account_.remote_on_rank += r.times.on_rank;
      account_.remote_run += r.times.run;
      account_.trial_seconds += r.times.run;
      outcomes[r.id] = std::move(r.outcome);
      ++credit[static_cast<std::size_t>(status->MPI_SOURCE - 1)];
      ++done;
      progressed = true;
    }
    if (progressed)
      backoff.progressed();
    else
      backoff.idle();
  }
  account_.jobs += static_cast<std::int64_t>(jobs.size());
  const double wall = seconds_since(batch_start);
  account_.batch_seconds += wall;
  account_.slot_seconds += wall * slots();
  return outcomes;
}

void serve_trials(int threads) {
  const int rank = world_rank();
  if (MPI_Send(&threads, 1, MPI_INT, 0, kSlots, MPI_COMM_WORLD) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Send failed");
  const std::optional<long> kill_at = kill_after_jobs(rank);
  long jobs_received = 0;
  std::shared_ptr<const gp::Evaluator> evaluator;
  TrialSlots slots(threads);
  std::map<std::uint64_t, Clock::time_point> arrived;  // of the jobs on this rank
  Backoff backoff;
  try {
    for (;;) {
      bool progressed = false;
      for (TrialSlots::Finished& f : slots.take_finished()) {
        const auto at = arrived.find(f.id);
        send_text(outcome_text(f.id, f.outcome, {f.seconds, seconds_since(at->second)}), 0, kOutcome);
        arrived.erase(at);
        progressed = true;
      }
      if (const std::optional<MPI_Status> status = probe(0, MPI_ANY_TAG)) {
        progressed = true;
        const std::string text = receive_text(*status);
        const auto arrival = Clock::now();
        if (status->MPI_TAG == kStop) return;
        if (status->MPI_TAG == kConfig) {
          evaluator = std::make_shared<const gp::Evaluator>(
              tasks::genome_evaluator(config_from_toml(text, "the configuration rank 0 sent")));
        } else if (status->MPI_TAG == kJob) {
          if (kill_at && ++jobs_received == *kill_at) std::raise(SIGKILL);
          if (!evaluator) throw std::runtime_error("a trial job before any configuration");
          auto received = std::make_shared<const ReceivedJob>(parse_job(text));
          arrived[received->id] = arrival;
          slots.submit(received->id, [evaluator, received] { return gp::run_trial_job(*evaluator, received->job()); });
        }
      }
      if (progressed)
        backoff.progressed();
      else
        backoff.idle();
    }
  } catch (const std::exception& e) {
    // Rank 0 waits for this rank's outcomes: end the job rather than leave it waiting.
    fmt::print(stderr, "snakebot: rank {}: {}; aborting the job (continue it with --resume)\n", rank, e.what());
    std::fflush(stderr);
    abort_job(2);
  }
}

}  // namespace snakebot::cluster
