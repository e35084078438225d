// Tests for core/error.h: a UserError is one printable line whatever input its message quotes.
#include <gtest/gtest.h>

#include <string>

#include "core/config.h"
#include "core/error.h"

namespace snakebot {
namespace {

TEST(UserErrorMessage, LineBreaksAndControlCharactersBecomeEscapes) {
  EXPECT_EQ(std::string(UserError("a\nb\rc\x01\x7f"
                                  "d\te")
                            .what()),
            "a\\nb\\rc\\x01\\x7fd\\x09e");
  EXPECT_EQ(std::string(UserError("plain: text, \"quoted\" and ünïcode").what()),
            "plain: text, \"quoted\" and ünïcode");
}

TEST(UserErrorMessage, ABadValueQuotedFromTheInputStaysOnOneLine) {
  // Found by the config and damage_spec fuzz targets (tests/fuzz/regressions/): toml++ quotes the
  // character it saw, and the damage spec is quoted whole.
  for (const auto& set : {std::string("damage.spec=\"3,\\n7\""), std::string("fitness.task=t\nx")}) {
    try {
      load_config({}, {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const UserError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      EXPECT_NE(m.find("\\n"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace snakebot
