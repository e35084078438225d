// Tests for core/preset.cpp: every configs/presets/NAME.toml is compiled in as the preset NAME, and its overrides
// give the configuration the file itself gives; an unknown name is refused with the known ones.
#include "core/preset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

const fs::path kPresets = fs::path(SNAKEBOT_SOURCE_DIR) / "configs/presets";

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Preset, TunnelSetsItsWorldAndItsTaskAsOverrides) {
  EXPECT_EQ(sorted(preset_overrides("tunnel")),
            (std::vector<std::string>{"fitness.task='tunnel'", "world.name='tunnel'"}));  // TOML literal strings
  EXPECT_EQ(preset_overrides("head"), std::vector<std::string>{"fitness.task='head'"});
}

TEST(Preset, EveryPresetFileIsCompiledInAndItsOverridesGiveWhatTheFileGives) {
  int presets = 0;
  for (const auto& entry : fs::directory_iterator(kPresets)) {
    if (entry.path().extension() != ".toml") continue;
    ++presets;
    const std::string name = entry.path().stem().string();
    const std::vector<std::string> overrides = preset_overrides(name);
    EXPECT_FALSE(overrides.empty()) << name;
    for (const std::string& o : overrides) EXPECT_NE(o.find('='), std::string::npos) << name << ": " << o;
    // Loading the file as --config is the independent reading of the same values.
    EXPECT_EQ(to_toml(load_config({}, overrides)), to_toml(load_config({entry.path().string()}))) << name;
  }
  EXPECT_EQ(presets, 4);
  // And a preset changes something: the tunnel's configuration is not the defaults'.
  EXPECT_NE(to_toml(load_config({}, preset_overrides("tunnel"))), to_toml(load_config()));
}

TEST(Preset, AnUnknownPresetIsRefusedWithTheKnownOnes) {
  try {
    preset_overrides("sidewinding.toml");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--preset sidewinding.toml: unknown preset (known: sidewinding, forward, tunnel, head)");
  }
  EXPECT_THROW(preset_overrides(""), UserError);
}

}  // namespace
}  // namespace snakebot
