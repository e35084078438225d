// Tests for cli/mpi_launch.cpp: whether this process is a rank of an mpirun job, from the variables that Open MPI
// and PMI launchers set; what is not a whole, consistent pair of them is no launch.
#include "cli/mpi_launch.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <optional>
#include <string>

namespace snakebot::cli {
namespace {

// Sets the launchers' variables for one test and restores the process's own afterwards.
class MpiEnvironment : public ::testing::Test {
 protected:
  static constexpr const char* kNames[] = {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMI_SIZE", "PMI_RANK"};
  void SetUp() override {
    for (const char* n : kNames) {
      if (const char* v = std::getenv(n)) saved_[n] = v;
      unsetenv(n);
    }
  }
  void TearDown() override {
    for (const char* n : kNames) {
      if (saved_.contains(n))
        setenv(n, saved_[n].c_str(), 1);
      else
        unsetenv(n);
    }
  }
  static void set(const char* name, const char* value) { setenv(name, value, 1); }
  std::map<std::string, std::string> saved_;
};

TEST_F(MpiEnvironment, APlainProcessIsNoRank) {
  EXPECT_FALSE(mpi_launch().has_value());
  EXPECT_FALSE(secondary_rank());
}

TEST_F(MpiEnvironment, OpenMpisVariablesGiveTheSizeAndRank) {
  set("OMPI_COMM_WORLD_SIZE", "4");
  set("OMPI_COMM_WORLD_RANK", "2");
  const auto launch = mpi_launch();
  ASSERT_TRUE(launch.has_value());
  EXPECT_EQ(launch->size, 4);
  EXPECT_EQ(launch->rank, 2);
  EXPECT_TRUE(secondary_rank());
  set("OMPI_COMM_WORLD_RANK", "0");
  EXPECT_FALSE(secondary_rank());  // rank 0 reports the errors
}

TEST_F(MpiEnvironment, PmisVariablesServeWhenOpenMpisAreAbsent) {
  set("PMI_SIZE", "3");
  set("PMI_RANK", "1");
  ASSERT_TRUE(mpi_launch().has_value());
  EXPECT_EQ(mpi_launch()->size, 3);
  EXPECT_EQ(mpi_launch()->rank, 1);
}

TEST_F(MpiEnvironment, AnIncompleteOrInconsistentPairIsNoLaunch) {
  set("OMPI_COMM_WORLD_SIZE", "4");
  EXPECT_FALSE(mpi_launch().has_value());  // no rank
  set("OMPI_COMM_WORLD_RANK", "4");
  EXPECT_FALSE(mpi_launch().has_value());  // rank beyond the size
  set("OMPI_COMM_WORLD_RANK", "-1");
  EXPECT_FALSE(mpi_launch().has_value());
  set("OMPI_COMM_WORLD_RANK", "");
  EXPECT_FALSE(mpi_launch().has_value());
  set("OMPI_COMM_WORLD_RANK", "one");
  EXPECT_FALSE(mpi_launch().has_value());
  set("OMPI_COMM_WORLD_SIZE", "0");
  set("OMPI_COMM_WORLD_RANK", "0");
  EXPECT_FALSE(mpi_launch().has_value());  // a job of no ranks
}

}  // namespace
}  // namespace snakebot::cli
