#pragma once
// The tests' scratch directories: every file a test writes goes into one of these, never to a fixed name
// under /tmp or into the working directory, so that tests can run in parallel and leave nothing behind.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace snakebot::test {

// A directory for one test, empty at the start and removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("snakebot_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace snakebot::test
