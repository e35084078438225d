// The main() of snakebot_cluster_mpi_tests (tests/cluster/mpi/*_test.cpp), which ctest runs as one job of 2
// ranks (cluster.mpi.*): MPI is held for the whole run, and every rank runs every test, in the same order,
// so that the collective calls of each test pair up across the ranks. Rank 0 prints GoogleTest's report; the
// other ranks print only their failures, each line naming the rank. The job fails when any rank fails.
#include <gtest/gtest.h>

#include <cstdio>

#include "cluster/mpi_collectives.h"

namespace {

class RankFailures : public testing::EmptyTestEventListener {
 public:
  explicit RankFailures(int rank) : rank_(rank) {}
  void OnTestPartResult(const testing::TestPartResult& result) override {
    if (result.failed())
      std::fprintf(stderr, "rank %d: %s:%d: Failure\n%s\n", rank_, result.file_name() ? result.file_name() : "?",
                   result.line_number(), result.message());
  }
  void OnTestEnd(const testing::TestInfo& test) override {
    if (test.result()->Failed())
      std::fprintf(stderr, "rank %d: [  FAILED  ] %s.%s\n", rank_, test.test_suite_name(), test.name());
  }

 private:
  int rank_;
};

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const snakebot::cluster::MpiSession mpi;
  if (mpi.size() < 2) {
    std::fprintf(stderr, "snakebot_cluster_mpi_tests: needs 2 or more ranks: mpiexec -np 2 %s\n", argv[0]);
    return 1;
  }
  if (mpi.rank() != 0) {
    testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailures(mpi.rank()));
  }
  return RUN_ALL_TESTS();
}
