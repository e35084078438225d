#include "core/dir_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>

#include "core/error.h"
#include "core/files.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;

// The locks this process holds, by canonical directory path: a nested writer of the same directory shares
// its entry (flock on a second open() of the same file would block against the first).
struct Held {
  int fd = -1;
  int users = 0;
};
std::mutex g_mutex;
std::map<std::string, Held> g_held;

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

std::string lock_file(const fs::path& dir) { return (dir / kLockFileName).string(); }

enum class Flock { Taken, Busy, Failed };

// flock without waiting, tried again for a few milliseconds: another writer's look at the directories above
// its own (held_above) holds a shared lock on their .lock files for a moment, which is not a holder.
Flock try_flock(int fd, int operation) {
  for (int attempt = 0;; ++attempt) {
    if (::flock(fd, operation | LOCK_NB) == 0) return Flock::Taken;
    if (errno == EINTR) continue;
    if (errno != EWOULDBLOCK) return Flock::Failed;  // e.g. ENOLCK: NFSv3 without a lock manager
    if (attempt == 25) return Flock::Busy;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool same_file(int fd, const std::string& path) {
  struct stat opened {
  }, named{};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
         opened.st_ino == named.st_ino;
}

// What the holder writes into its lock file, one "key value" line each, read back by describe_holder.
std::string holder_text() {
  char host[256] = "?";
  if (::gethostname(host, sizeof host) != 0) host[0] = '?', host[1] = '\0';
  host[sizeof host - 1] = '\0';
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char since[32];
  std::strftime(since, sizeof since, "%Y-%m-%d %H:%M:%S", &local);
  std::string command = try_read_file("/proc/self/cmdline").value_or("");  // argv, each ended by a NUL
  while (!command.empty() && command.back() == '\0') command.pop_back();
  for (char& c : command)
    if (c == '\0') c = ' ';
  if (command.size() > 300) command = command.substr(0, 300) + "...";
  return fmt::format("pid {}\nhost {}\nsince {}\ncommand {}\n", ::getpid(), host, since, one_line(command));
}

// The "key value" lines of a lock file.
std::map<std::string, std::string> holder_fields(int fd) {
  char buf[4096];
  const ssize_t n = ::pread(fd, buf, sizeof buf, 0);
  std::map<std::string, std::string> fields;
  std::string_view text(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    const std::size_t space = line.find(' ');
    if (space != std::string_view::npos) fields[std::string(line.substr(0, space))] = line.substr(space + 1);
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  return fields;
}

// "pid N on HOST since TIME (COMMAND)" from a locked file's text.
std::string describe_holder(int fd) {
  std::map<std::string, std::string> fields = holder_fields(fd);
  if (!fields.count("pid")) return "another process (which has not written its name into .lock yet)";
  std::string who = "pid " + fields["pid"];
  if (fields.count("host")) who += " on " + fields["host"];
  if (fields.count("since")) who += " since " + fields["since"];
  if (fields.count("command")) who += " (" + fields["command"] + ")";
  return who;
}

[[noreturn]] void in_use(const std::string& dir, const std::string& inside, const std::string& holder) {
  throw UserError(fmt::format("{}: {}in use by {}; one writer per directory: wait for it to end, or stop it", dir,
                              inside.empty() ? "" : "inside " + inside + ", ", holder));
}

// The directories above `dir` up to the first this process holds: when another process holds one of them,
// the holder described. Each is looked at with a shared lock taken and dropped at once.
std::optional<std::pair<std::string, std::string>> held_above(const fs::path& dir) {
  for (fs::path p = dir.parent_path();; p = p.parent_path()) {
    if (g_held.count(p.string())) return std::nullopt;  // checked when this process took it
    const int fd = ::open(lock_file(p).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      const Flock got = try_flock(fd, LOCK_SH);
      std::optional<std::pair<std::string, std::string>> holder;
      if (got == Flock::Taken) ::flock(fd, LOCK_UN);
      // A .lock above that is not a writer's (another program's file of that name, locked by it) does not
      // count: a writer says who it is right after locking, so one that has not said so a moment later isn't.
      if (got == Flock::Busy && !holder_fields(fd).count("pid"))
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (got == Flock::Busy && holder_fields(fd).count("pid"))
        holder = std::make_pair(p.string(), describe_holder(fd));
      ::close(fd);
      if (holder) return holder;
    }
    if (p == p.parent_path()) return std::nullopt;
  }
}

// Opens and locks DIR/.lock (creating it when missing). `created`: whether this call made the file.
int lock_directory(const std::string& shown, const fs::path& dir, bool& created) {
  const std::string path = lock_file(dir);
  for (;;) {
    created = true;
    int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) {
      created = false;
      fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
      if (fd < 0 && errno == ENOENT) continue;  // its holder removed it between the two calls
    }
    if (fd < 0) throw UserError(fmt::format("{}: cannot write: {}", path, errno_text(errno)));
    const Flock got = try_flock(fd, LOCK_EX);
    if (got == Flock::Busy) {
      const std::string holder = describe_holder(fd);
      ::close(fd);
      in_use(shown, "", holder);
    }
    if (got == Flock::Failed) {
      const int err = errno;
      if (created) ::unlink(path.c_str());
      ::close(fd);
      throw UserError(fmt::format("{}: cannot lock: {} (docs/CLUSTER.md, \"Locks on a shared file system\")", path,
                                  errno_text(err)));
    }
    // A holder removes the file before it unlocks it: the file locked must still be the one under its name.
    if (same_file(fd, path)) return fd;
    ::close(fd);
  }
}

// Removes the directories a failed DirLock created, from `dir` up to `first_new`; only empty ones go.
void remove_created(const fs::path& dir, const fs::path& first_new) {
  if (first_new.empty()) return;
  std::error_code ec;
  for (fs::path p = dir;; p = p.parent_path()) {
    if (!fs::remove(p, ec) || p == first_new || p == p.parent_path()) return;
  }
}

}  // namespace

DirLock::DirLock(const std::string& dir) {
  std::error_code ec;
  fs::path absolute = fs::absolute(dir, ec).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();  // "DIR/"
  fs::path first_new;                                                  // the outermost directory this call creates
  for (fs::path p = absolute; !fs::exists(p, ec) && p != p.parent_path(); p = p.parent_path()) first_new = p;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UserError(fmt::format("{}: cannot write: it exists and is not a directory", dir));
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("{}: cannot write: {}", dir, ec.message()));
  const fs::path canonical = fs::canonical(dir, ec);
  if (ec) throw UserError(fmt::format("{}: cannot write: {}", dir, ec.message()));

  const std::lock_guard<std::mutex> guard(g_mutex);
  if (auto it = g_held.find(canonical.string()); it != g_held.end()) {
    ++it->second.users;
    path_ = canonical.string();
    return;
  }
  bool created = false;
  int fd = -1;
  try {
    fd = lock_directory(dir, canonical, created);
  } catch (const UserError&) {
    remove_created(absolute, first_new);
    throw;
  }
  // Taken before looking above, so that of two writers, one on a directory and one on a directory inside
  // it, at least one sees the other.
  if (const auto holder = held_above(canonical)) {
    if (created) ::unlink(lock_file(canonical).c_str());
    ::close(fd);
    remove_created(absolute, first_new);
    in_use(dir, holder->first, holder->second);
  }
  // Written in place, not replaced as every other file is (core/files.h): the lock belongs to this inode.
  // A failed write only costs the holder's name in a second writer's message.
  const std::string text = holder_text();
  [[maybe_unused]] const bool written =
      ::ftruncate(fd, 0) == 0 && ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
  g_held[canonical.string()] = {fd, 1};
  path_ = canonical.string();
}

DirLock::DirLock(DirLock&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }

DirLock::~DirLock() {
  if (path_.empty()) return;
  const std::lock_guard<std::mutex> guard(g_mutex);
  const auto it = g_held.find(path_);
  if (it == g_held.end() || --it->second.users > 0) return;
  // Removed while still locked: a writer that opened it meanwhile finds, once it has the lock, that the
  // name is gone (lock_directory) and starts again.
  const std::string file = lock_file(path_);
  if (same_file(it->second.fd, file)) ::unlink(file.c_str());
  ::close(it->second.fd);
  g_held.erase(it);
}

}  // namespace snakebot
