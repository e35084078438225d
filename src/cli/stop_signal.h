#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a long command: the first one asks the command to stop at the next
// safe point (for evolve: after the current generation, with its checkpoint written); a second one
// restores the default action and re-raises, ending the process at once.
namespace snakebot::cli {

// The exit status of a long command stopped this way: the conventional status of a process stopped by
// SIGINT (128 + 2), used after a clean stop too, so that scripts can tell an interrupted run from a
// finished one.
inline constexpr int kInterruptedStatus = 130;

class StopSignal {
 public:
  StopSignal();   // installs the handlers
  ~StopSignal();  // restores the previous ones
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const;
};

}  // namespace snakebot::cli
