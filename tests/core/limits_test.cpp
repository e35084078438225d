// Tests for core/limits.h, as core/files.cpp, core/config.cpp, gp/genome_xml.cpp, gp/checkpoint.cpp and
// report/recording.cpp apply it. The limits for hostile input (docs/HARDENING.md "Limits"): a file, config,
// genome, checkpoint or recording that asks for absurd sizes is refused with one line, before the memory it
// asks for is allocated. (Migrant messages: tests/cluster/migration_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/config.h"
#include "core/error.h"
#include "core/files.h"
#include "gp/checkpoint.h"
#include "gp/genome_xml.h"
#include "report/recording.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

// The UserError `f` throws ("" when it throws none), checked to be one line.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  return "";
}

TEST(InputLimits, AFileAboveTheLimitIsRefusedBeforeItIsRead) {
  const test::ScratchDir scratch("limits");
  const std::string path = scratch / "huge.toml";
  std::ofstream(path).close();
  fs::resize_file(path, std::uintmax_t{1} << 30);  // 1 GiB, sparse: nothing is written, only its size is set
  const std::string e = error_of([&] { read_file(path); });
  EXPECT_NE(e.find(path + ": cannot read: larger than 512 MiB"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { load_config({path}); }).find("larger than 512 MiB"), std::string::npos);
  EXPECT_NE(error_of([&] { gp::read_genome_file(path); }).find("larger than 512 MiB"), std::string::npos);
}

TEST(InputLimits, AnEndlessStreamIsStoppedAtTheLimit) {
  const std::string e = error_of([] { load_config({"/dev/zero"}); });
  EXPECT_NE(e.find("/dev/zero: cannot read: larger than 512 MiB"), std::string::npos) << e;
}

TEST(InputLimits, AbsurdPopulationsStepsAndTreesAreRefusedByTheirRanges) {
  const auto config_error = [](const std::string& set) { return error_of([&] { load_config({}, {set}); }); };
  EXPECT_NE(config_error("gp.population=1000000000").find("out of range [2, 1000000]"), std::string::npos);
  EXPECT_NE(config_error("trial.steps=1000000000").find("out of range [1, 100000]"), std::string::npos);
  EXPECT_NE(config_error("gp.max_nodes=1000000").find("out of range [1, 100000]"), std::string::npos);
  EXPECT_NE(config_error("gp.generations=1000000000").find("out of range"), std::string::npos);
  // Each in range, but together a population whose trees could need 400 million nodes (6 GB).
  const std::string e = config_error("gp.population=1000000");
  EXPECT_NE(e.find("gp.population (1000000) x gp.max_nodes (200) x 2 expressions = 400000000 nodes is above the "
                   "limit of 100000000"),
            std::string::npos)
      << e;
  EXPECT_EQ(config_error("gp.population=250000"), "");  // 10^8 nodes at most: allowed
}

// <add> nested `levels` deep, a full binary tree of 2^levels - 1 nodes with `time` leaves.
std::string full_tree(int levels) {
  if (levels == 1) return "<time/>";
  const std::string child = full_tree(levels - 1);
  return "<add>" + child + child + "</add>";
}

TEST(InputLimits, AGenomeOfMoreNodesOrBytesThanTheLimitIsRefused) {
  const std::string wide = "<genome><GenH>" + full_tree(17) + "</GenH><GenV><time/></GenV></genome>";  // 131071 nodes
  const std::string e = error_of([&] { gp::parse_genome_xml(wide, "wide.xml"); });
  EXPECT_NE(e.find("wide.xml:1: GenH has more than 100000 nodes"), std::string::npos) << e;
  const std::string fits = "<genome><GenH>" + full_tree(16) + "</GenH><GenV><time/></GenV></genome>";  // 65535
  EXPECT_EQ(gp::parse_genome_xml(fits, "fits.xml").h.nodes.size(), 65535u);

  const std::string padded = std::string(kMaxGenomeBytes, ' ') + "<genome/>";
  EXPECT_NE(error_of([&] { gp::parse_genome_xml(padded, "padded.xml"); }).find("above the limit of 64 MiB"),
            std::string::npos);
}

std::string small_checkpoint() { return read_file(SNAKEBOT_SOURCE_DIR "/tests/fuzz/corpus/checkpoint/small.json"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(InputLimits, ACheckpointOutsideTheConfigsRangesIsRefused) {
  const std::string text = small_checkpoint();
  ASSERT_NO_THROW(gp::parse_checkpoint(text, "ok.json"));
  const auto error = [](const std::string& t) { return error_of([&] { gp::parse_checkpoint(t, "cp.json"); }); };
  EXPECT_NE(error(replaced(text, "\"generation\": 1,", "\"generation\": -1,")).find("generation -1 is outside"),
            std::string::npos);
  EXPECT_NE(error(replaced(text, "\"generation\": 1,", "\"generation\": 2000000,")).find("is outside"),
            std::string::npos);
  // A million and one genomes: refused by their count, before one of them is parsed.
  std::string many = "[";
  for (int i = 0; i <= kMaxPopulation; ++i) many += i ? ",\"\"" : "\"\"";
  many += "]";
  const std::size_t from = text.find("\"population\": [");
  const std::size_t to = text.find(']', from);
  ASSERT_NE(from, std::string::npos);
  std::string hostile = text;
  hostile.replace(from, to + 1 - from, "\"population\": " + many);
  EXPECT_NE(error(hostile).find("\"population\" must be an array of at most 1000000 genomes"), std::string::npos)
      << error(hostile);
}

TEST(InputLimits, ARecordingOfMoreSegmentsThanABodyMayHaveIsRefused) {
  const std::string text = read_file(SNAKEBOT_SOURCE_DIR "/tests/fuzz/corpus/recording/flat.json");
  ASSERT_NO_THROW(report::parse_recording(text, "ok.json"));
  const std::string hostile = replaced(text, "\"segments\":15", "\"segments\":1000000000");
  const std::string e = error_of([&] { report::parse_recording(hostile, "rec.json"); });
  EXPECT_NE(e.find("rec.json: body.segments must be in [2, 100]"), std::string::npos) << e;
}

}  // namespace
}  // namespace snakebot
