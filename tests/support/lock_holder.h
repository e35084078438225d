#pragma once
// Another process that holds a directory's lock (core/dir_lock.h) until it is killed: the first writer of
// the one-writer tests, so that the writer under test meets a real holder, not a lock of its own process.
// Also a snapshot of a directory's files, for "the second writer changed nothing".
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/dir_lock.h"

namespace snakebot::test {

class LockHolder {
 public:
  // Forks a child that locks `dir` (creating it) and waits; returns once the child holds the lock.
  explicit LockHolder(const std::string& dir) {
    int ready[2];
    if (::pipe(ready) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(ready[0]);
      char answer = 'n';
      try {
        const DirLock lock(dir);
        answer = 'y';
        [[maybe_unused]] const ssize_t n = ::write(ready[1], &answer, 1);
        for (;;) ::pause();
      } catch (...) {
        [[maybe_unused]] const ssize_t n = ::write(ready[1], &answer, 1);
        ::_exit(1);
      }
    }
    ::close(ready[1]);
    char answer = 'n';
    held_ = pid_ > 0 && ::read(ready[0], &answer, 1) == 1 && answer == 'y';
    ::close(ready[0]);
  }
  ~LockHolder() { kill(); }
  LockHolder(const LockHolder&) = delete;
  LockHolder& operator=(const LockHolder&) = delete;

  bool held() const { return held_; }
  pid_t pid() const { return pid_; }

  // SIGKILL, as a crash or `kill -9` ends a writer: no destructor runs, its .lock file stays behind.
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  bool held_ = false;
};

// Every file under `dir` (relative path -> contents), directories as "NAME/" -> "".
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(e.path(), dir).string();
    if (e.is_directory()) {
      files[name + "/"] = "";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      files[name] = text.str();
    }
  }
  return files;
}

}  // namespace snakebot::test
