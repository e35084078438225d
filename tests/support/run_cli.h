#pragma once
// Runs the real `snakebot` binary for CLI tests: exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace snakebot::test {

struct CliRun {
  int status = -1;  // exit status, or -1 when the process did not exit normally (crash, signal)
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `args` is pasted into a shell command line after the binary: quote paths that need it.
inline CliRun run_snakebot(const std::string& args) {
  static std::atomic<int> counter{0};
  namespace fs = std::filesystem;
  const fs::path base =
      fs::temp_directory_path() / ("snakebot_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const fs::path out = base.string() + ".out", err = base.string() + ".err";
  const std::string cmd =
      std::string("'") + SNAKEBOT_BINARY + "' " + args + " </dev/null >'" + out.string() + "' 2>'" + err.string() + "'";
  CliRun r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

}  // namespace snakebot::test
