#include "cluster/mpi_collectives.h"

#include <mpi.h>

#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "core/error.h"

namespace snakebot::cluster {
namespace {

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string(what) + " failed");
}

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> d(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), d.begin(), 0);
  return d;
}

std::vector<std::string> split(const std::vector<char>& buffer, const std::vector<int>& counts) {
  std::vector<std::string> texts;
  std::size_t at = 0;
  for (int c : counts) {
    texts.emplace_back(buffer.data() + at, static_cast<std::size_t>(c));
    at += static_cast<std::size_t>(c);
  }
  return texts;
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::vector<std::string> allgather(const std::string& mine) {
  const int n = world_size();
  int my_count = static_cast<int>(mine.size());
  std::vector<int> counts(n);
  check(MPI_Allgather(&my_count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  const std::vector<int> displs = displacements(counts);
  std::vector<char> buffer(static_cast<std::size_t>(displs.back() + counts.back()) + 1);
  check(MPI_Allgatherv(mine.data(), my_count, MPI_CHAR, buffer.data(), counts.data(), displs.data(), MPI_CHAR,
                       MPI_COMM_WORLD),
        "MPI_Allgatherv");
  return split(buffer, counts);
}

std::vector<std::string> gather_to_root(const std::string& mine) {
  const int n = world_size();
  const int rank = world_rank();
  int my_count = static_cast<int>(mine.size());
  std::vector<int> counts(n);
  check(MPI_Gather(&my_count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  const std::vector<int> displs = displacements(counts);
  std::vector<char> buffer(rank == 0 ? static_cast<std::size_t>(displs.back() + counts.back()) + 1 : 1);
  check(MPI_Gatherv(mine.data(), my_count, MPI_CHAR, buffer.data(), counts.data(), displs.data(), MPI_CHAR, 0,
                    MPI_COMM_WORLD),
        "MPI_Gatherv");
  if (rank != 0) return {};
  return split(buffer, counts);
}

std::vector<std::string> exchange(const std::vector<std::string>& to) {
  const int n = world_size();
  std::vector<int> send_counts(n), recv_counts(n);
  std::string send;
  for (int r = 0; r < n; ++r) {
    send_counts[r] = static_cast<int>(to[r].size());
    send += to[r];
  }
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Alltoall");
  const std::vector<int> send_displs = displacements(send_counts), recv_displs = displacements(recv_counts);
  std::vector<char> buffer(static_cast<std::size_t>(recv_displs.back() + recv_counts.back()) + 1);
  send.push_back('\0');  // a valid pointer even when nothing is sent
  check(MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), MPI_CHAR, buffer.data(), recv_counts.data(),
                      recv_displs.data(), MPI_CHAR, MPI_COMM_WORLD),
        "MPI_Alltoallv");
  return split(buffer, recv_counts);
}

void agree_or_throw(const std::string& error) {
  for (const std::string& e : allgather(error))
    if (!e.empty()) throw UserError(e);
}

void abort_job(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::abort();
}

}  // namespace snakebot::cluster
