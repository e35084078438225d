// Tests for core/damage_spec.cpp: which joints a damage spec names (seed Section 3.3), and the specs it refuses.
#include "core/damage_spec.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace snakebot {
namespace {

using V = std::vector<int>;

TEST(Damage, CountsSpreadEvenlyAlongTheBody) {
  EXPECT_EQ(damaged_joints("", 14), V{});
  EXPECT_EQ(damaged_joints("k:0", 14), V{});
  EXPECT_EQ(damaged_joints("k:1", 14), V{7});
  EXPECT_EQ(damaged_joints("k:2", 14), (V{4, 9}));
  EXPECT_EQ(damaged_joints("k:4", 14), (V{2, 5, 8, 11}));
  EXPECT_EQ(damaged_joints("k:8", 14), (V{1, 2, 4, 6, 7, 9, 11, 12}));
  EXPECT_EQ(damaged_joints("k:14", 14), (V{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(damaged_joints("k:3", 4), (V{0, 2, 3}));  // 5/4, 10/4, 15/4 rounded half up, minus 1
}

TEST(Damage, ExplicitIndicesAreJoints) {
  EXPECT_EQ(damaged_joints("3,7,11", 14), (V{3, 7, 11}));
  EXPECT_EQ(damaged_joints("11,0", 14), (V{0, 11}));
  EXPECT_EQ(damaged_joints("13", 14), V{13});
}

TEST(Damage, BadSpecsAreUserErrors) {
  for (const char* bad : {"14", "99", "3,3", "k:15", "k:", "k:-1", "-1", "3,,4", "3,", " 3", "a", "k4", "1e3"})
    EXPECT_THROW(damaged_joints(bad, 14), UserError) << bad;
}

// The message names what is wrong, without the source (the caller adds where the spec came from).
TEST(Damage, EachBadSpecSaysWhatIsWrongWithIt) {
  const auto message = [](const std::string& spec, int joints) {
    try {
      damaged_joints(spec, joints);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("k:15", 14), "\"k:15\": the body has only 14 joints");
  EXPECT_EQ(message("14", 14), "joint 14 is out of range: the body has joints 0..13");
  EXPECT_EQ(message("3,7,3", 14), "joint 3 is listed twice in \"3,7,3\"");
  EXPECT_EQ(message("k:x", 14), "\"k:x\" is not \"\", \"k:N\" or a comma-separated list of joint indices");
  EXPECT_EQ(message("1234567", 14), "\"1234567\" is not \"\", \"k:N\" or a comma-separated list of joint indices");
}

TEST(Damage, ASpreadOfEveryJointIsEachJointOnce) {
  for (int joints : {1, 2, 5, 14, 30}) {
    std::vector<int> all(joints);
    for (int j = 0; j < joints; ++j) all[j] = j;
    EXPECT_EQ(damaged_joints("k:" + std::to_string(joints), joints), all) << joints;
  }
}

}  // namespace
}  // namespace snakebot
