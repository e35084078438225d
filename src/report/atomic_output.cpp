#include "report/atomic_output.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace snakebot::report {
namespace fs = std::filesystem;
namespace {

std::string temp_name(const fs::path& p) { return p.string() + ".tmp." + std::to_string(::getpid()); }

// Writes and closes `path`; false (with errno's reason in `why`) on any failure.
bool write_whole(const fs::path& path, const std::string& contents, std::string& why) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (out) return true;
  why = std::error_code(errno, std::generic_category()).message();
  return false;
}

[[noreturn]] void fail(const fs::path& what, const std::string& why) {
  throw UserError(what.string() + ": cannot write: " + why);
}

void fill_new_directory(const fs::path& dir, const std::vector<OutputFile>& files) {
  std::error_code ec;
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (ec) fail(dir, ec.message());
  const fs::path tmp = temp_name(dir);
  fs::remove_all(tmp, ec);
  if (!fs::create_directory(tmp, ec)) fail(dir, ec ? ec.message() : "cannot create " + tmp.string());
  std::string why;
  for (const auto& [name, contents] : files) {
    if (!write_whole(tmp / name, contents, why)) {
      fs::remove_all(tmp, ec);
      fail(dir / name, why);
    }
  }
  fs::rename(tmp, dir, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    fail(dir, "cannot rename the finished output into place");
  }
}

void replace_in_directory(const fs::path& dir, const std::vector<OutputFile>& files) {
  std::vector<fs::path> written;
  std::error_code ec;
  std::string why;
  const auto undo = [&] {
    for (const fs::path& p : written) fs::remove(p, ec);
  };
  for (const auto& [name, contents] : files) {
    const fs::path tmp = temp_name(dir / name);
    written.push_back(tmp);
    if (!write_whole(tmp, contents, why)) {
      undo();
      fail(dir / name, why);
    }
  }
  // All temporary files are complete: only renames remain.
  for (std::size_t i = 0; i < files.size(); ++i) {
    fs::rename(written[i], dir / files[i].first, ec);
    if (ec) {
      undo();
      fail(dir / files[i].first, ec.message());
    }
  }
}

}  // namespace

void write_files_atomically(const std::string& dir, const std::vector<OutputFile>& files) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return fill_new_directory(dir, files);
  if (!fs::is_directory(status)) fail(dir, "it exists and is not a directory");
  replace_in_directory(dir, files);
}

}  // namespace snakebot::report
