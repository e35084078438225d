#pragma once
// The few MPI operations the archipelago needs, on MPI_COMM_WORLD, with text payloads. All of them are
// blocking collectives, called by every rank at the same point of the same generation, so the exchange
// is deterministic and no rank can wait for a message that never comes.
#include <string>
#include <vector>

namespace snakebot::cluster {

// MPI_Init_thread / MPI_Finalize. MPI is called from the main thread only (TBB workers never do), so
// MPI_THREAD_FUNNELED is enough.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

int world_rank();
int world_size();

// Every rank's text, indexed by rank, on every rank.
std::vector<std::string> allgather(const std::string& mine);
// Every rank's text on rank 0 (elsewhere: empty).
std::vector<std::string> gather_to_root(const std::string& mine);
// to[r] is sent to rank r; returns what each rank sent to this one, indexed by sender.
std::vector<std::string> exchange(const std::vector<std::string>& to);

// Collective error check: when any rank has a non-empty `error`, every rank throws snakebot::UserError
// with the lowest such rank's message, so all ranks stop together instead of some waiting forever.
void agree_or_throw(const std::string& error);

// Ends every rank of the job (an unexpected failure on one rank would otherwise leave the rest blocked).
[[noreturn]] void abort_job(int status);

}  // namespace snakebot::cluster
