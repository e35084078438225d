// Tests for core/files.cpp: whole files read byte for byte, and output replaced through a temporary file so that
// a failure leaves the old output (or none) and no half-written file or temporary behind; TemporaryFile, the
// temporary beside an output that another program writes, renamed over it or removed.
#include "core/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include "core/error.h"
#include "support/error_of.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

using test::error_of;

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The names in `dir` (not recursive).
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

TEST(Files, ReadFileReturnsEveryByteAsWritten) {
  const test::ScratchDir scratch("files");
  const std::string bytes("a\0b\r\n\xff\x01 end", 11);
  put(scratch / "bin", bytes);
  EXPECT_EQ(read_file(scratch / "bin"), bytes);
  EXPECT_EQ(try_read_file(scratch / "bin"), bytes);
  put(scratch / "empty", "");
  EXPECT_EQ(read_file(scratch / "empty"), "");
  // Larger than the 64 KiB read buffer: the pieces are joined in order.
  std::string big;
  for (int i = 0; i < 100000; ++i) big += static_cast<char>('a' + i % 26);
  put(scratch / "big", big);
  EXPECT_EQ(read_file(scratch / "big"), big);
}

TEST(Files, AMissingFileIsNulloptForTryReadAndAnOpenErrorForRead) {
  const test::ScratchDir scratch("files");
  const std::string missing = scratch / "missing.txt";
  EXPECT_EQ(try_read_file(missing), std::nullopt);
  EXPECT_EQ(error_of([&] { read_file(missing); }), missing + ": cannot open: No such file or directory");
}

TEST(Files, ADirectoryOpensButCannotBeRead) {
  const test::ScratchDir scratch("files");
  const std::string dir = scratch.path().string();
  EXPECT_EQ(error_of([&] { read_file(dir); }), dir + ": cannot read: Is a directory");
  EXPECT_EQ(error_of([&] { try_read_file(dir); }), dir + ": cannot read: Is a directory");
}

TEST(Files, WriteFileAtomicallyCreatesAndReplacesAndLeavesNoTemporary) {
  const test::ScratchDir scratch("files");
  const std::string path = scratch / "out.txt";
  write_file_atomically(path, "first");
  EXPECT_EQ(read_file(path), "first");
  write_file_atomically(path, "second, longer than the first");
  EXPECT_EQ(read_file(path), "second, longer than the first");
  write_file_atomically(path, "");
  EXPECT_EQ(read_file(path), "");
  EXPECT_EQ(names_in(scratch.path()), std::set<std::string>{"out.txt"});
}

TEST(Files, WriteFileAtomicallyIntoAMissingDirectorySaysWhyAndLeavesNothing) {
  const test::ScratchDir scratch("files");
  const std::string path = scratch / "no/such/dir/out.txt";
  EXPECT_EQ(error_of([&] { write_file_atomically(path, "x"); }), path + ": cannot write: No such file or directory");
  EXPECT_TRUE(names_in(scratch.path()).empty());
}

TEST(Files, WriteFileAtomicallyOverADirectoryKeepsTheDirectoryAndRemovesTheTemporary) {
  const test::ScratchDir scratch("files");
  const std::string path = scratch / "taken";
  fs::create_directory(path);
  put(scratch / "taken/inside", "kept");
  const std::string error = error_of([&] { write_file_atomically(path, "x"); });
  EXPECT_EQ(error.rfind(path + ": cannot write: ", 0), 0u) << error;  // rename(2) over a directory fails
  EXPECT_EQ(read_file(scratch / "taken/inside"), "kept");
  EXPECT_EQ(names_in(scratch.path()), std::set<std::string>{"taken"});
}

TEST(Files, WriteFilesAtomicallyMakesANewDirectoryWithItsParents) {
  const test::ScratchDir scratch("files");
  const std::string dir = scratch / "a/b/out";
  write_files_atomically(dir, {{"one.txt", "1"}, {"two.txt", "22"}});
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"one.txt", "two.txt"}));
  EXPECT_EQ(read_file(dir + "/one.txt"), "1");
  EXPECT_EQ(read_file(dir + "/two.txt"), "22");
  EXPECT_EQ(names_in(scratch / "a/b"), std::set<std::string>{"out"});  // no out.tmp.PID beside it
}

TEST(Files, AFailedNewDirectoryIsNotCreatedAtAll) {
  const test::ScratchDir scratch("files");
  const std::string dir = scratch / "out";
  // The second file's subdirectory does not exist: its write fails after the first file was written.
  const std::string error = error_of([&] { write_files_atomically(dir, {{"one.txt", "1"}, {"sub/two.txt", "2"}}); });
  EXPECT_EQ(error, dir + "/sub/two.txt: cannot write: No such file or directory");
  EXPECT_TRUE(names_in(scratch.path()).empty());  // neither out nor out.tmp.PID
}

TEST(Files, AnExistingDirectoryKeepsItsOtherFilesAndGetsTheNewOnes) {
  const test::ScratchDir scratch("files");
  const std::string dir = scratch.path().string();
  put(scratch / "other.txt", "mine");
  put(scratch / "one.txt", "old");
  write_files_atomically(dir, {{"one.txt", "new"}, {"two.txt", "2"}});
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"one.txt", "other.txt", "two.txt"}));
  EXPECT_EQ(read_file(scratch / "one.txt"), "new");
  EXPECT_EQ(read_file(scratch / "two.txt"), "2");
  EXPECT_EQ(read_file(scratch / "other.txt"), "mine");
}

TEST(Files, AFailureInAnExistingDirectoryLeavesEveryFileOld) {
  const test::ScratchDir scratch("files");
  const std::string dir = scratch.path().string();
  put(scratch / "one.txt", "old");
  const std::string error = error_of([&] { write_files_atomically(dir, {{"one.txt", "new"}, {"sub/two.txt", "2"}}); });
  EXPECT_EQ(error, dir + "/sub/two.txt: cannot write: No such file or directory");
  EXPECT_EQ(read_file(scratch / "one.txt"), "old");            // not replaced: nothing was renamed
  EXPECT_EQ(names_in(dir), std::set<std::string>{"one.txt"});  // and one.txt.tmp.PID was removed
}

TEST(Files, WriteFilesAtomicallyRefusesAPathThatIsAFile) {
  const test::ScratchDir scratch("files");
  const std::string path = scratch / "plain";
  put(path, "text");
  EXPECT_EQ(error_of([&] {
              write_files_atomically(path, {{"a", "1"}});
            }),
            path + ": cannot write: it exists and is not a directory");
  EXPECT_EQ(read_file(path), "text");
}

TEST(Files, RemoveStaleTemporariesRemovesOnlyTemporaryFilesOfThatDirectory) {
  const test::ScratchDir scratch("files");
  put(scratch / "history.csv", "kept");
  put(scratch / "history.csv.tmp.4242", "stale");
  put(scratch / "checkpoint.json.tmp.1", "stale");
  fs::create_directory(scratch / "run.tmp.77");  // a directory, not a file: kept
  fs::create_directory(scratch / "sub");
  put(scratch / "sub/x.tmp.5", "not recursive: kept");
  remove_stale_temporaries(scratch.path().string());
  EXPECT_EQ(names_in(scratch.path()), (std::set<std::string>{"history.csv", "run.tmp.77", "sub"}));
  EXPECT_EQ(names_in(scratch / "sub"), std::set<std::string>{"x.tmp.5"});
  remove_stale_temporaries(scratch / "missing");  // a directory that does not exist: nothing to do, no error
}

TEST(CoreFiles, ATemporaryFileStandsBesideItsPathAndGoesWhenNotPutInPlace) {
  const test::ScratchDir dir("files_temporary");
  const std::string out = dir / "plot.svg";
  put(out, "old");
  {
    const TemporaryFile tmp(out, ".svg");
    EXPECT_EQ(tmp.path(), out + ".tmp." + std::to_string(::getpid()) + ".svg");
    put(tmp.path(), "half");
  }
  EXPECT_EQ(read_file(out), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
}

TEST(CoreFiles, PutInPlaceReplacesThePathWholeAndLeavesNoTemporary) {
  const test::ScratchDir dir("files_put_in_place");
  const std::string out = dir / "plot.svg";
  put(out, "old");
  {
    TemporaryFile tmp(out, ".svg");
    put(tmp.path(), "new");
    tmp.put_in_place();
  }
  EXPECT_EQ(read_file(out), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
}

TEST(CoreFiles, AWriteThatCannotBePutInPlaceNamesThePathAndLeavesNoTemporary) {
  const test::ScratchDir dir("files_cannot_write");
  const std::string out = dir / "taken";
  fs::create_directories(out + "/inside");  // rename() cannot put a file over a directory that holds one
  try {
    write_file_atomically(out, "text");
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(out + ": cannot write: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
}

}  // namespace
}  // namespace snakebot
