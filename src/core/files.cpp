#include "core/files.h"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace snakebot {
namespace fs = std::filesystem;
namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

std::string temp_name(const fs::path& p) { return fmt::format("{}.tmp.{}", p.string(), ::getpid()); }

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

std::optional<std::string> try_read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return std::nullopt;
  const auto too_big = [&] {
    std::fclose(f);
    return UserError(
        fmt::format("{}: cannot read: larger than {} MiB, the limit for an input file", path, kMaxInputBytes >> 20));
  };
  // A regular file says its size before anything is read; a pipe or device (/dev/zero) is stopped at the limit.
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > kMaxInputBytes)
    throw too_big();
  std::string text;
  char buf[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) {
    if (text.size() + got > kMaxInputBytes) throw too_big();
    text.append(buf, got);
  }
  const bool failed = std::ferror(f) != 0;
  const int read_errno = errno;  // e.g. EISDIR: fopen succeeds on a directory, fread does not
  std::fclose(f);
  if (failed) throw UserError(fmt::format("{}: cannot read: {}", path, errno_text(read_errno)));
  return text;
}

std::string read_file(const std::string& path) {
  std::optional<std::string> text = try_read_file(path);
  if (!text) throw UserError(fmt::format("{}: cannot open: {}", path, errno_text(errno)));
  return std::move(*text);
}

TemporaryFile::TemporaryFile(std::string path, std::string_view suffix)
    : target_(std::move(path)), temporary_(temp_name(target_) + std::string(suffix)) {}

TemporaryFile::~TemporaryFile() {
  if (!placed_) std::remove(temporary_.c_str());
}

void TemporaryFile::put_in_place() {
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail(target_, errno_text(errno));
  placed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view text) {
  TemporaryFile tmp(path);
  const auto cannot_write = [&](int err) { fail(path, errno_text(err)); };  // tmp goes as the error leaves
  std::FILE* f = std::fopen(tmp.path().c_str(), "wb");
  if (f == nullptr) cannot_write(errno);
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) {
    const int err = errno;
    std::fclose(f);
    cannot_write(err);
  }
  if (std::fclose(f) != 0) cannot_write(errno);  // fclose flushes: a full disk shows up here
  tmp.put_in_place();
}

void write_files_atomically(const std::string& dir, const std::vector<OutputFile>& files) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return fill_new_directory(dir, files);
  if (!fs::is_directory(status)) fail(dir, "it exists and is not a directory");
  replace_in_directory(dir, files);
}

void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.find(".tmp.") != std::string::npos) fs::remove(entry.path(), ec);
  }
}

}  // namespace snakebot
