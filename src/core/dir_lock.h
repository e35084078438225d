#pragma once
// One writer per directory (issue 37): every command that writes a run, experiment or campaign directory
// holds a DirLock on it for as long as it writes, so that two processes on one directory (a second `nohup`
// of the same command) cannot mix their files.
//
// The lock is flock(2) on DIR/.lock, taken without waiting: a second writer stops at once, before it has
// changed anything, with one line naming the directory and the holder (pid, host, start time, command,
// which the holder writes into the file after locking). The kernel drops the lock when its process ends,
// however it ends, so a killed writer (SIGKILL included) leaves no stale lock: at most a stale .lock file,
// which the next writer locks and rewrites. A holder removes DIR/.lock when it lets go, so a finished
// command leaves its directory as it would without the lock.
//
// The rule for directories inside one another:
//   - each writer locks the directory it writes: `experiment paper` its DIR, each section DIR/NAME, each
//     GP run DIR/NAME/runs/run_NN; these are distinct files, which one process can hold at once;
//   - locking a directory this process already holds (the same directory, by its canonical path) is a
//     no-op that shares the lock (`evolve` writing its report while its run directory is held);
//   - a directory inside one that another process holds cannot be locked either: a `report` or
//     `evolve --resume` of a run inside a campaign that `experiment paper` is writing is refused.
// So a process never waits for itself, and two processes never write one directory tree.
//
// On a shared file system flock behaves as that file system's locks do (docs/CLUSTER.md, "Locks on a shared
// file system").
#include <string>
#include <string_view>

namespace snakebot {

// The name of the lock file inside a locked directory; code that looks at what a directory holds skips it
// (is_lock_file), so that it never makes a directory look non-empty or foreign.
inline constexpr std::string_view kLockFileName = ".lock";
inline bool is_lock_file(std::string_view file_name) { return file_name == kLockFileName; }

class DirLock {
 public:
  // Creates `dir` (and its parents) when it does not exist, then locks it. Throws snakebot::UserError
  //   "DIR: cannot write: REASON"  when DIR cannot be created or is not a directory;
  //   "DIR: in use by pid N on HOST since TIME (COMMAND); one writer per directory, wait for it to end or
  //    stop it"                   when another process holds DIR, or a directory DIR is inside of
  //                               ("DIR: inside ANCESTOR, in use by ...").
  // A directory this call created is removed again when it throws.
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(DirLock&& other) noexcept;
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  DirLock& operator=(DirLock&&) = delete;

  // The canonical path of the locked directory.
  const std::string& path() const { return path_; }

 private:
  std::string path_;  // empty once moved from
};

}  // namespace snakebot
