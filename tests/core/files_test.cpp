// Tests for core/files.cpp: the one way an output reaches its place, a temporary file beside it renamed over
// it (write_file_atomically, and TemporaryFile for files another program writes), which a failure or an
// early return never leaves behind.
#include "core/files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CoreFiles, ATemporaryFileStandsBesideItsPathAndGoesWhenNotPutInPlace) {
  const test::ScratchDir dir("files_temporary");
  const std::string out = dir / "plot.svg";
  write(out, "old");
  {
    const TemporaryFile tmp(out, ".svg");
    EXPECT_EQ(tmp.path(), out + ".tmp." + std::to_string(::getpid()) + ".svg");
    write(tmp.path(), "half");
  }
  EXPECT_EQ(read_file(out), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
}

TEST(CoreFiles, PutInPlaceReplacesThePathWholeAndLeavesNoTemporary) {
  const test::ScratchDir dir("files_put_in_place");
  const std::string out = dir / "plot.svg";
  write(out, "old");
  {
    TemporaryFile tmp(out, ".svg");
    write(tmp.path(), "new");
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
