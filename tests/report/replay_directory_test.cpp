// Tests for report/replay_directory.cpp, the output of `snakebot replay`: the recording, the five figures as SVG
// files with their XML declaration and the page, written at once; a genome file recorded into its directory
// under the directory's lock, and nothing left behind when the genome or the lock is refused.
#include "report/replay_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "report/replay_page.h"
#include "support/fixtures.h"
#include "support/lock_holder.h"
#include "support/scratch_dir.h"
#include "support/svg.h"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

const std::set<std::string> kReplayFiles{"recording.json", "top_view.svg",  "cs_around_cm.svg", "ground_contacts.svg",
                                         "front_view.svg", "side_view.svg", "report.html"};

Config short_trials() { return load_config({}, {"trial.steps=20"}); }

TEST(ReplayDirectory, WriteReplayWritesTheRecordingTheFiguresAndThePage) {
  const test::ScratchDir scratch("replay_directory");
  const Recording r = test::record_moving(short_trials());
  const std::string out = scratch / "replay";
  write_replay(r, out, {10, 5});
  EXPECT_EQ(names_in(out), kReplayFiles);
  EXPECT_EQ(to_json(read_recording_file(out + "/recording.json")), to_json(r));
  // Each figure as gait_figures draws it, with the options given, as a file of its own.
  for (const Figure& f : gait_figures(r, {10, 5}))
    EXPECT_EQ(read_file(out + "/" + f.name + ".svg"), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + f.svg) << f.name;
  EXPECT_EQ(test::count_class(read_file(out + "/top_view.svg"), "snapshot"), 3);  // steps 0, 10, 20
  EXPECT_TRUE(test::xmllint_ok(out + "/side_view.svg"));
  // The page of the recording and of the same figures.
  const std::string page = read_file(out + "/report.html");
  EXPECT_EQ(page, replay_page_html(r, gait_figures(r, {10, 5})));
  EXPECT_NE(page.find(R"(<figure id="figure-front_view">)"), std::string::npos);
}

TEST(ReplayDirectory, AnExistingDirectoryKeepsItsOtherFiles) {
  const test::ScratchDir scratch("replay_directory");
  std::ofstream(scratch / "notes.txt") << "mine";
  std::ofstream(scratch / "top_view.svg") << "old";
  write_replay(test::record_moving(short_trials()), scratch.path().string());
  std::set<std::string> expected = kReplayFiles;
  expected.insert("notes.txt");
  EXPECT_EQ(names_in(scratch.path()), expected);
  EXPECT_EQ(read_file(scratch / "notes.txt"), "mine");
  EXPECT_NE(read_file(scratch / "top_view.svg"), "old");
}

TEST(ReplayDirectory, AGenomeFileIsRecordedUnderTheConfigAndItsResultReturned) {
  const test::ScratchDir scratch("replay_directory");
  const std::string genome = scratch / "moving.xml";
  std::ofstream(genome) << test::kMovingGenomeXml;
  const std::string out = scratch / "a/b/replay";  // created, parents too
  const Recording r = replay_genome_file(short_trials(), genome, out);
  EXPECT_EQ(r.frames.size(), 21u);  // the start pose and 20 steps: the config was used
  EXPECT_EQ(r.genome, genome);
  EXPECT_EQ(names_in(out), kReplayFiles);  // the lock file is gone with the lock
  EXPECT_EQ(read_recording_file(out + "/recording.json").result, r.result);
  // The same as recording the genome directly.
  EXPECT_EQ(to_json(r), to_json(record_trial(short_trials(), gp::read_genome_file(genome), genome)));
}

TEST(ReplayDirectory, ABadGenomeIsRefusedBeforeTheDirectoryIsMade) {
  const test::ScratchDir scratch("replay_directory");
  const std::string genome = scratch / "bad.xml";
  std::ofstream(genome) << "<genome><GenH>";
  const std::string out = scratch / "replay";
  EXPECT_THROW(replay_genome_file(short_trials(), genome, out), UserError);
  EXPECT_THROW(replay_genome_file(short_trials(), scratch / "missing.xml", out), UserError);
  EXPECT_FALSE(fs::exists(out));
}

TEST(ReplayDirectory, ADirectoryAnotherProcessHoldsIsLeftAsItIs) {
  const test::ScratchDir scratch("replay_directory");
  const std::string genome = scratch / "moving.xml";
  std::ofstream(genome) << test::kMovingGenomeXml;
  const std::string out = scratch / "replay";
  const test::LockHolder holder(out);
  ASSERT_TRUE(holder.held());
  const auto before = test::snapshot(out);
  try {
    replay_genome_file(short_trials(), genome, out);
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by pid " + std::to_string(holder.pid())), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(test::snapshot(out), before);
  EXPECT_TRUE(fs::exists(out));  // the holder's directory is not removed
}

}  // namespace
}  // namespace snakebot::report
